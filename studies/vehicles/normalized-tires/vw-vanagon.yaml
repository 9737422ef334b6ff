# vw-vanagon on the study's normalized tire curve with the per-axle cornering stiffness below (the
# shipped studies/vehicles/vehicles/vw-vanagon.yaml runs on CommonRoad's PAC2002 file instead).
# VW Vanagon: CommonRoad's parameters_vehicle3.yaml (commonroad-vehicle-models 3.0.2, BSD-3-Clause,
# Copyright 2020 Technical University of Munich; Althoff & Würsching, "CommonRoad: Vehicle Models", 2020,
# Tab. 6), mapped to latdyn's parameters as studies/vehicles/vehicles/SOURCE.md explains.
name: vw-vanagon-normalized
description: VW Vanagon (CommonRoad vehicle 3) on the normalized tire curve (its Cα per axle), no property file
source: commonroad-vehicle-models 3.0.2, vehiclemodels/parameters/parameters_vehicle3.yaml and parameters_tire.yaml
wheelbase_m: 2.471928                # a + b
cg_to_rear_axle_m: 1.321136398         # b
mass_kg: 1478.897963777                  # m
yaw_inertia_kgm2: 2473.117691556        # I_z
cg_height_m: 0.747816742              # h_cg
stability_factor: 1.042402445        # (T_f + T_r)/2 / (2 h_cg)
front_roll_stiffness_coeff: 0.882353943   # roll-stiffness share of the springs K_sf T_f^2 : K_sr T_r^2, times l/b
rear_roll_stiffness_coeff: 1.135060499    # the rear share times l/a
front_cornering_stiffness_n_per_rad: 84982.521589083   # -p_ky1 (= mu C_Sf) x static front wheel load m g b/(2l)
rear_cornering_stiffness_n_per_rad: 74025.038121085    # -p_ky1 (= mu C_Sr) x static rear wheel load m g a/(2l)
friction_mu0: 1.0489                 # p_dy1, the single-track model's mu
friction_load_slope: 0.0           # CommonRoad's friction does not fall with load

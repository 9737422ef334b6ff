# bmw-320i on the study's normalized tire curve with the per-axle cornering stiffness below (the
# shipped studies/vehicles/vehicles/bmw-320i.yaml runs on CommonRoad's PAC2002 file instead).
# BMW 320i: CommonRoad's parameters_vehicle2.yaml (commonroad-vehicle-models 3.0.2, BSD-3-Clause,
# Copyright 2020 Technical University of Munich; Althoff & Würsching, "CommonRoad: Vehicle Models", 2020,
# Tab. 6), mapped to latdyn's parameters as studies/vehicles/vehicles/SOURCE.md explains.
name: bmw-320i-normalized
description: BMW 320i (CommonRoad vehicle 2) on the normalized tire curve (its Cα per axle), no property file
source: commonroad-vehicle-models 3.0.2, vehiclemodels/parameters/parameters_vehicle2.yaml and parameters_tire.yaml
wheelbase_m: 2.5789128                # a + b
cg_to_rear_axle_m: 1.422717094         # b
mass_kg: 1093.295233467                  # m
yaw_inertia_kgm2: 1791.599530012        # I_z
cg_height_m: 0.574868954              # h_cg
stability_factor: 1.196281335        # (T_f + T_r)/2 / (2 h_cg)
front_roll_stiffness_coeff: 1.020225973   # roll-stiffness share of the springs K_sf T_f^2 : K_sr T_r^2, times l/b
rear_roll_stiffness_coeff: 0.97511162    # the rear share times l/a
front_cornering_stiffness_n_per_rad: 64848.346654012   # -p_ky1 (= mu C_Sf) x static front wheel load m g b/(2l)
rear_cornering_stiffness_n_per_rad: 52700.132939843    # -p_ky1 (= mu C_Sr) x static rear wheel load m g a/(2l)
friction_mu0: 1.0489                 # p_dy1, the single-track model's mu
friction_load_slope: 0.0           # CommonRoad's friction does not fall with load

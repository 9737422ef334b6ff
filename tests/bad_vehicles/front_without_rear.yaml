# a vehicle file without `preset` that gives the front tires' stiffness and not the rear's
name: half
wheelbase_m: 2.6
cg_to_rear_axle_m: 1.4
mass_kg: 1200
yaw_inertia_kgm2: 1800
stability_factor: 1.3
rear_roll_stiffness_coeff: 1.0
cg_height_m: 0.55
front_cornering_stiffness_n_per_rad: 50000
friction_mu0: 1.0
friction_load_slope: 0.0

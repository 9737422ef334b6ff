# a vehicle file without `preset` that leaves out the yaw inertia
name: incomplete
wheelbase_m: 2.6
cg_to_rear_axle_m: 1.4
mass_kg: 1200
stability_factor: 1.3
rear_roll_stiffness_coeff: 1.0
cg_height_m: 0.55
cornering_stiffness_n_per_rad: 50000
friction_mu0: 1.0
friction_load_slope: 0.0

# a vehicle file with a negative front cornering stiffness
name: negative
preset: small
front_cornering_stiffness_n_per_rad: -40000
rear_cornering_stiffness_n_per_rad: 50000

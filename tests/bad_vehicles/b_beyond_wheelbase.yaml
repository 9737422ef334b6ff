# a vehicle file whose mass centre lies behind the rear axle
name: tail-heavy
preset: medium
wheelbase_m: 2.5
cg_to_rear_axle_m: 2.7

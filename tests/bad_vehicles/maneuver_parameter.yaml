# a vehicle file that gives a maneuver parameter
name: fast
preset: medium
speed_mps: 30

# a steering_ratio other than the table's on-centre ratio (16)
name: off-centre
preset: medium
steering_ratio: 18
steering_ratio_table: ratio_rising.csv

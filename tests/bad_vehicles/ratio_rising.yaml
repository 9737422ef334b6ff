# a valid vehicle with a variable steering ratio, for the studies that may not use it so
name: rising-ratio
preset: medium
steering_ratio_table: ratio_rising.csv

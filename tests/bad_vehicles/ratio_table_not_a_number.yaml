# a steering-ratio table with a word for a ratio
name: quick-rack
preset: medium
steering_ratio_table: ratio_not_a_number.csv

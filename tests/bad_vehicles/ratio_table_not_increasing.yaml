# a steering-ratio table whose steering-wheel angles go back
name: backwards
preset: medium
steering_ratio_table: ratio_not_increasing.csv

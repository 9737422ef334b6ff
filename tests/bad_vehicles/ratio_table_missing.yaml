# a steering-ratio table that is not there
name: no-table
preset: medium
steering_ratio_table: no_such_table.csv

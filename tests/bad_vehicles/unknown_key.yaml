# a vehicle file with a misspelt parameter (tests/bad_studies/vehicle_file_unknown_key.yaml)
name: typo
preset: medium
mas_kg: 1200

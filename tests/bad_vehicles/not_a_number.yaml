# a vehicle file whose mass is a word
name: heavy
preset: suv
mass_kg: heavy

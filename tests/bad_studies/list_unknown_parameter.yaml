# expect: list_unknown_parameter.yaml:8:8
# expect: mas: `mas` is not a parameter (did you mean `mass_kg`?)
name: x
vehicle: medium
design:
  list:
    - {m: 1200}
    - {mas: 1300}

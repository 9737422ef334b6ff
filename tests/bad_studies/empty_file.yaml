# expect: empty_file.yaml:3:1
# expect: (document): the study is empty: it needs at least `name`, `vehicle` and `design`

# expect: grid_over_max_runs.yaml:6:3
# expect: design: the design has 1000000000 runs, more than the default max_runs = 10000000; add `max_runs: 1000000000` to run it
name: x
vehicle: medium
design:
  full_factorial:
    m: {span_pct: 50, steps: 1000}
    iz: {span_pct: 50, steps: 1000}
    sf: {span_pct: 50, steps: 1000}

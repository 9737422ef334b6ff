# expect: max_runs_lowered.yaml:5:11
# expect: max_runs: the design has 121 runs, more than max_runs = 100; raise `max_runs` to run it
name: x
vehicle: medium
max_runs: 100
design:
  full_factorial:
    m: {span_pct: 50, steps: 11}
    iz: {span_pct: 50, steps: 11}

# expect: tire_varies_mu0.yaml:9:5: friction_mu0:
# expect: µ0 and su, Grau's friction law, do not apply to them
name: x
vehicle: medium
model: {tire: {front: ../../data/tires/chrono-sedan-pac2002.tir, rear: ../../data/tires/chrono-sedan-pac2002.tir}}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
    mu0: {span_pct: 10, steps: 3}

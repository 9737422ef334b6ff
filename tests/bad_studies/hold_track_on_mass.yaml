# expect: hold_track_on_mass.yaml:7:46
# expect: hold_track: `hold_track` applies to cg_height_m only, not mass_kg
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11, hold_track: true}

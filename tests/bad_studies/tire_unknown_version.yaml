# expect: bad_tires/unknown_version.tir:4:
# expect: unknown_version.tir:4: PROPERTY_FILE_FORMAT: `MF_52X` is not a version
name: x
vehicle: medium
model: {tire: {front: ../bad_tires/unknown_version.tir, rear: ../bad_tires/unknown_version.tir}}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}

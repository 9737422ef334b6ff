# Experiment: the b variation of the medium car without its -15 % run, the edge of stability
# (§4.3: "values of b that are more than 15 % smaller than nominal tend to result in an unstable
# oversteer response"). Table 5.1's b slopes of the time responses lie between the fits with and
# without that run: they depend on a single run the reproduction cannot pin down.
name: exp-b-without-edge
description: Medium car, b from -12 % to +15 % in the printed code's steps (the -15 % run left out), listing as printed.
vehicle: medium
model: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}
design:
  one_at_a_time:
    b: {levels: [1.452, 1.5014999999999998, 1.551, 1.6004999999999998, 1.65, 1.6994999999999998, 1.7489999999999997, 1.7984999999999998, 1.8479999999999999, 1.8974999999999997]}
analysis:
  - kind: simple
    name: table-5.1
    semi_log: [b]
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]

# `latdyn run studies/handling` runs every study in this folder into data/runs/handling/<name>/,
# then builds the handling report (Bode plots, understeer gradients, sine with dwell, one-at-a-time
# variations on the frequency-response characteristic values) into data/runs/handling/report/.
report: handling

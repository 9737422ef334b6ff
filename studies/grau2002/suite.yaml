# `latdyn run studies/grau2002` runs every study in this folder into data/runs/grau2002/<name>/,
# then builds the dissertation's report (figures, comparison with the published tables,
# the corrected physics side by side) into data/runs/grau2002/report/.
report: grau2002
published: data/published/grau2002

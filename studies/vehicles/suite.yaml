# `latdyn run studies/vehicles` runs every study in this folder into data/runs/vehicles/<name>/,
# then builds the vehicles report (one table per study and vehicle) into data/runs/vehicles/report/.
# The real vehicles are vehicle files under vehicles/ (SOURCE.md: where their values come from).
report: vehicles

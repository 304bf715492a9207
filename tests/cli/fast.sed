# fast.sed -- how tests/cli/run.sh shortens the commands it extracts from
# README.md and docs/cli.md, so that the whole layer takes seconds: the
# same commands, options and outputs, on shorter durations, coarser sweeps
# and fewer tolerances.  One rule per expensive option.
s/--duration 600/--duration 5/
s/--duration 1200 (.*)--settle 1000/--duration 4 \1--settle 2/
s/--duration 60/--duration 2 --tolerances 1e-3,1e-4/
s/--wind-range 0:25:1 /--wind-range 8:9:1 --t-max 30 /
s/--global-evals 24/--global-evals 3 --local-evals 1 --wind-range 0:30:1/
s|orbit  models/benchmark/S1_graded24.cfg --wind 10|orbit models/verification/den_hartog_taut.cfg --set cable.elements=8 --set aero.elements=4 --set damping.ratio=0.05 --set aero.diameter=0.3 --wind 12.2|

# The sweep speed benchmark of docs/sweeps.md: 1,000 realistic 60 s runs of
# EA (paper Table I), one per sensor seed, summary only.
#   tools/nsnt-sweep bench/sweep_ea_1000.yaml --out out/sweep_ea_1000
# prints the wall time (a second invocation on the same folder runs nothing:
# remove the folder to time it again).
name: sweep_ea_1000
scenario: ../scenarios/EA.yaml
duration: 60
seeds: {first: 1, count: 1000}

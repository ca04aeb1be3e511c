# A Monte Carlo of EA (paper Table I, realistic mode): the same run with 100
# sensor seeds (camera noise, jitter, dropouts and outliers, encoders), to show
# how far the steady error and the pose estimate's error spread over them.
#   tools/nsnt-sweep sweeps/EA_monte_carlo.yaml && tools/nsnt-sweep plot out/sweeps/EA_monte_carlo
name: EA_monte_carlo
scenario: ../scenarios/EA.yaml
seeds: {first: 1, count: 100}
plot:
  histograms: [errors.position_rms_steady_m, errors.position_max_steady_m, errors.heading_max_steady_rad,
               estimation.position_rms_m]

# Fault replay on EA (scenarios/EA.yaml, 50 s instead of 120 s, realistic mode):
# the DSP's HAL clock jumps 200 ms back at t = 20 s; the camera's
# capture stamps (the PC's clock) do not follow.
# tests/host_sim/fault_scenarios_test.cpp runs it; docs/scenarios.md, "faults:".
name: fault_clock_step_back
duration: 50.0
vehicle:
  trailers:                 # trailer 1 is hitched to the tractor; the last is guided
    - {L: 0.229, Lh: 0.048}
    - {L: 0.229, Lh: 0.048}
    - {L: 0.229, Lh: 0.032}
  # Assumption: the paper gives no wheel radius or track width; these are
  # plausible values for its laboratory tractor. omega_m = 10 rad/s is the paper's.
  tractor: {wheel_radius: 0.05, track_width: 0.3, max_wheel_speed: 10.0}
controller:
  rate_hz: 100
  outer_loop: {law: samson, k0: 90.0, xi: 1.0}
  # Realistic mode only (docs/realistic_mode.md): the firmware's wheel PI loops (1 kHz)
  # and its pose estimator. The predictor uses the TRUE geometry above.
  wheel_loop: {kp: 4.0, ki: 330.0}
  estimator: {gain_position: 0.05, gain_heading: 0.03, gate_position: 0.03, gate_heading: 0.15,
              gate_growth: 0.01, silence_timeout: 5.0, latency_compensation: true, stop_ramp: 1.0}
  # no model: the controller uses the exact vehicle (rho_i = rho_hi = 1 in eq. 29)
reference: {kind: lissajous, ax: 0.4, ay: 0.3, wx: 0.1, wy: 0.15, px: 0.0, py: 0.0,
            cx: 0.0, cy: 0.0, direction: backward}
initial:
  beta: [0.0, 0.0, 0.0]
  pose_offset: {theta: 0.1, x: 0.05, y: -0.05}   # q_N(0) = q_Nr(0) + offset
# The realistic mode (docs/realistic_mode.md): the testbed of Sec. VI. --ideal parses and
# checks these sections but does not use them.
drives:
  # maxon EC 45 flat 50 W, 24 V winding (maxon catalogue data, docs/realistic_mode.md)
  motor: {resistance: 0.942, inductance: 0.000363, torque_constant: 0.036, rotor_inertia: 0.0000135,
          no_load_current: 0.238, nominal_voltage: 24.0}
  gearbox: {ratio: 47.0, efficiency: 0.75, inertia: 0.00000091}  # 47:1 is the paper's; the rest assumed
  load: {mass: 4.0, rolling_resistance: 0.02, wheel_inertia: 0.00005}  # assumptions (~4 kg vehicle)
  supply_voltage: 24.0
  current_limit: 5.0        # assumption: the drive's current limit
  wheel_loop_hz: 1000
sensors:
  wheel_encoder: {counts_per_rev: 94000}  # assumption: 500-line encoder x4 on the motor, x47 gearbox
  joint_encoder: {bits: 14, offsets: [0.0, 0.0, 0.0]}  # Hengstler AD36, 14 bit (paper)
  # uEye UI-1240SE-C, 1280x1024 at 25 Hz over a ~2 x 1.6 m area: ~1.5 mm/px,
  # marker centroid to ~0.3-0.5 px -> 0.7 mm; heading from two LEDs ~0.1 m apart.
  camera: {rate_hz: 25.0, latency: 0.08, jitter: 0.004, jitter_distribution: uniform,
           sigma_position: 0.0007, sigma_heading: 0.01, dropout_probability: 0.002,
           outlier_probability: 0.002, outlier_magnitude: 0.05, outlier_heading: 0.3}
  seed: 1
faults:
  - {kind: clock_step, at: 20.0, step_us: -200000}

# EC of Table I (Michalek, "Cascade-like modular tracking controller for
# non-Standard N-Trailers", Sec. VI): forward tracking of an ellipse with small
# negative offsets (Lh = -0.008 m, joints ahead of the axles). The controller's
# model doubles every offset (L^h = -0.016 m, rho_h = +2.0 in eq. 29) to tame
# the J^-1 gain (about L/|Lh| per trailer, Remark 2) at the price of only
# ultimately bounded errors.
name: EC
# Two laps of the ellipse (one lap is 2 pi / 0.05 = 125.7 s); the default steady
# window (from duration/2 = 130 s) then covers one full lap after the transient.
duration: 260.0
vehicle:
  trailers:                 # trailer 1 is hitched to the tractor; the last is guided
    - {L: 0.229, Lh: -0.008}
    - {L: 0.229, Lh: -0.008}
    - {L: 0.229, Lh: -0.008}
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
  model:                    # what the controller believes (eq. 29)
    trailers: [{L: 0.229, Lh: -0.016}, {L: 0.229, Lh: -0.016}, {L: 0.229, Lh: -0.016}]
# x = 0.4 cos(0.05 t) written as 0.4 sin(0.05 t + pi/2); y = 0.3 sin(0.05 t).
reference: {kind: lissajous, ax: 0.4, ay: 0.3, wx: 0.05, wy: 0.05, px: 1.5707963267948966, py: 0.0,
            cx: 0.0, cy: 0.0, direction: forward}
# The paper reports that EC worked only from a start in a small neighbourhood
# of the reference, so the run starts on the closed loop's own steady orbit:
# beta(0) and the pose offset are the joint angles and -e_N that a run from
# beta = 0 settles to at the ellipse's start point (read at t = 251.33 s, two
# laps: beta = 0.3963, 0.6127, 0.7690 rad, e_N = -6.2 mrad, -2.1 mm, -1.9 mm).
# In the SIL the neighbourhood is wider. With L/|L^h| = 14 per trailer the
# J^-1 product amplifies by about 1e4: a start 1 cm / 0.02 rad off this one
# (--set 'initial.pose_offset={theta: 0.02, x: 0.01, y: 0.01}', --ideal)
# saturates the wheels (s up to 8.6) in 64 periods of the first 1.5 s, and its
# 14 mm error falls below 5 mm by t = 14 s, with no jackknife; even 10 cm
# (x = y = 0.1) recovers, after about 1 s of jackknife in the transient. Each
# ends on the same steady orbit (steady max 3.06 mm ideal, 3.6 mm realistic:
# bounded). From this start the ideal run never exceeds 3.06 mm and never
# jackknifes; the realistic one peaks at 4.2 mm and jackknifes for 5 periods
# from t = 0.11 s (1 period from the 1 cm start; ideal mode has none, so it
# comes with the drives and sensors; not analysed further).
initial:
  beta: [0.3963, 0.6127, 0.7690]
  pose_offset: {theta: 0.006, x: 0.002, y: 0.002}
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

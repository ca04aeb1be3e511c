# A 50-trailer chain for the speed figures (bench/README.md): EA's reference
# and gains, trailers with L = 0.2 m, Lh = 0.19 m, so that the gain of the
# J^-1 product, prod(L/Lh) ~ 13, stays moderate. Needs a build with
# NSNT_MAX_TRAILERS >= 50 (the SIL default is 64).
name: N50
duration: 120.0
vehicle:
  trailers:
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
    - {L: 0.2, Lh: 0.19}
  tractor: {wheel_radius: 0.05, track_width: 0.3, max_wheel_speed: 10.0}
controller:
  rate_hz: 100
  outer_loop: {law: samson, k0: 90.0, xi: 1.0}
reference: {kind: lissajous, ax: 0.4, ay: 0.3, wx: 0.1, wy: 0.15, px: 0.0, py: 0.0,
            cx: 0.0, cy: 0.0, direction: backward}
initial:
  beta: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  pose_offset: {theta: 0.1, x: 0.05, y: -0.05}

# expect: vehicle.tractor.max_wheel_speed: must lie in [0, 1000] rad/s, got
# line: 10
name: bad
duration: 10.0
vehicle:
  trailers:
    - {L: 0.229, Lh: 0.048}
    - {L: 0.229, Lh: 0.048}
    - {L: 0.229, Lh: 0.032}
  tractor: {wheel_radius: 0.05, track_width: 0.3, max_wheel_speed: -1.0}
controller:
  rate_hz: 100
  outer_loop: {law: samson, k0: 90.0, xi: 1.0}
reference: {kind: lissajous, ax: 0.4, ay: 0.3, wx: 0.1, wy: 0.15, direction: backward}
initial:
  beta: [0.0, 0.0, 0.0]
  pose_offset: {theta: 0.1, x: 0.05, y: -0.05}

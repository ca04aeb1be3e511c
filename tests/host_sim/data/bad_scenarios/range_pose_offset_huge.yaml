# expect: initial.pose_offset.x: must lie in [-1000, 1000] m, got 3e+38
# line: 14
name: bad
duration: 10.0
vehicle:
  trailers:
    - {L: 0.229, Lh: 0.048}
    - {L: 0.229, Lh: 0.048}
    - {L: 0.229, Lh: 0.032}
controller:
  outer_loop: {law: samson}
reference: {kind: lissajous, ax: 0.4, ay: 0.3, wx: 0.1, wy: 0.15, direction: backward}
initial:
  pose_offset: {theta: 0.1, x: 3e38, y: 0}

# expect: controller.wheel_loop.kp: must lie in (0, 1000] V/(rad/s), got 0
# line: 12
name: bad
duration: 10.0
vehicle:
  trailers:
    - {L: 0.229, Lh: 0.048}
    - {L: 0.229, Lh: 0.048}
    - {L: 0.229, Lh: 0.032}
controller:
  outer_loop: {law: samson}
  wheel_loop: {kp: 0, ki: 300}
reference: {kind: lissajous, ax: 0.4, ay: 0.3, wx: 0.1, wy: 0.15, direction: backward}

# expect: drives.motor.torque_constant: must lie in [0.0001, 10] N m/A, got 1e-09
# line: 15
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
drives:
  motor:
    torque_constant: 1e-9

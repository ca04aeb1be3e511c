# expect: drives.motor.rotor_inertia: must lie in [1e-09, 10] kg m^2, got 1e+30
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
  motor: {resistance: 0.942,
          rotor_inertia: 1e30}

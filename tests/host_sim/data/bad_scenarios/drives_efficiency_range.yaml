# expect: drives.gearbox.efficiency: must lie in [0.01, 1], got 1.2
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
drives:
  gearbox: {ratio: 47, efficiency: 1.2}

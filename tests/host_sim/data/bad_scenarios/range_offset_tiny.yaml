# expect: vehicle.trailers[1].Lh: |value| must lie in [0.001, 50] m, got 1e-20
# line: 8
name: bad
duration: 10.0
vehicle:
  trailers:
    - {L: 0.229, Lh: 0.048}
    - {L: 0.229, Lh: 1e-20}
controller:
  outer_loop: {law: samson}
reference: {kind: lissajous, ax: 0.4, ay: 0.3, wx: 0.1, wy: 0.15, direction: backward}

# expect: vehicle.trailers: the chain's gain prod max(1, L/|Lh|, |Lh|/L) = 1.25e+14 exceeds 1e+12
# line: 6
name: bad
duration: 10.0
vehicle:
  trailers:
    - {L: 50, Lh: 0.001}
    - {L: 50, Lh: 0.001}
    - {L: 50, Lh: 0.001}
    - {L: 0.001, Lh: 0.001}
controller:
  outer_loop: {law: samson}
reference: {kind: lissajous, ax: 0.4, ay: 0.3, wx: 0.1, wy: 0.15, direction: backward}

# expect: reference.ax: must lie in [0, 1000] m, got 1e+30
# line: 15
name: bad
duration: 10.0
vehicle:
  trailers: [{L: 0.229, Lh: 0.048}]
controller:
  outer_loop: {law: samson}
reference:
  kind: lissajous
  direction: backward
  ay: 0.3
  wx: 0.1
  wy: 0.15
  ax: 1e30

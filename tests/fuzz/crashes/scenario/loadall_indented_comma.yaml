# expect: controller.model.trailers: has 2 trailers, the vehicle3
# line:ailers:0                # trailer 1 is hitched to the tractor; the last is guidad
    - {L: 0.229, Lh: 0.048}
    - {L: 0.229, Lh: 0.048}
   , direction: backward}
initial:
  beta: [0.0, 0.0, 0.0]
` pose_offset: {theta: 0.1, x: 0.05, y: t: {theta: 0.1, x: 0.05, y: -0.05}

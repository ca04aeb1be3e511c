# EB's robustness against the model error of the last hitch offset (the
# paper's A2 discussion, Sec. V and VI): the controller's model sets
# L^h3 = rho_h3 * Lh3 (eq. 29), Lh3 = -0.008 m of scenarios/EB.yaml, so
# rho_h3 = -2 is Table I's L^h3 = +0.016 m and rho_h3 = 1 the exact model,
# which breaks A2 as the vehicle does; rho_h3 = 0 (L^h3 = 0) breaks A1 and
# nsnt refuses it. Against the start's lateral offset, three sensor seeds
# per point, realistic mode.
#   tools/nsnt-sweep sweeps/EB_rho_h3.yaml && tools/nsnt-sweep plot out/sweeps/EB_rho_h3
name: EB_rho_h3
scenario: ../scenarios/EB.yaml
axes:
  - key: controller.model.trailers[2].Lh
    name: rho_h3
    scale_by: vehicle.trailers[2].Lh
    values: [-12, -6, -4, -2, -1, -0.5, 0, 0.5, 1, 2]
  - key: initial.pose_offset.y
    name: offset_y_m
    values: [-0.01, -0.05, -0.1, -0.2]
seeds: [1, 2, 3]
plot:
  map: {x: rho_h3, y: offset_y_m, metric: errors.position_max_steady_m}
  histograms: [errors.position_max_steady_m]

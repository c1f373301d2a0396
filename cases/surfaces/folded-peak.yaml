# Adaptation across folds: the stepped plate of folded-plate.yaml with a peak that straddles
# its lower fold (at arc length s = 1). In the unfolded coordinates (s, y) the peak is
# u = exp(-50 r^2), r^2 = (s - 1.1)^2 + (y - 0.5)^2, so -lap_S u = (200 - 10000 r^2) u.
name: folded-peak
geometry:
  surfaces:
    - {id: low, type: bilinear, corners: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}
    - {id: ramp, type: bilinear, corners: [[1, 1, 0], [1.5, 1, 0.8660254037844386], [1.5, 0, 0.8660254037844386], [1, 0, 0]]}
    - {id: high, type: bilinear, corners: [[1.5, 0, 0.8660254037844386], [2.5, 0, 0.8660254037844386], [2.5, 1, 0.8660254037844386], [1.5, 1, 0.8660254037844386]]}
  patches:
    - {id: low, surface: low, sides: {u_max: foot}}
    - {id: ramp, surface: ramp, sides: {u_min: foot, u_max: top}}
    - {id: high, surface: high, sides: {u_min: top}}
metric:
  h: 0.1
problem:
  source: (200 - 10000 * (((x + 0.5773502691896258 * z) - 1.1)^2 + (y - 0.5)^2)) * exp(-50 * (((x + 0.5773502691896258 * z) - 1.1)^2 + (y - 0.5)^2))
  exact: exp(-50 * (((x + 0.5773502691896258 * z) - 1.1)^2 + (y - 0.5)^2))
  boundary:
    - {curves: [low.u_min, low.v_min, low.v_max, ramp.v_min, ramp.v_max, high.u_max, high.v_min, high.v_max], type: dirichlet, value: exact}
adapt:
  levels: 7
  max_points: 100000

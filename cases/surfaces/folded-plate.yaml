# A multi-patch model with folds: a plate stepped up by a ramp, three plane patches meeting at
# two sharp model edges of 60 degrees (one convex, one concave); the ramp's patch is given
# with the other orientation. Unfolded, the plate is the rectangle [0, 3] x [0, 1] in the arc
# length s = x + tan(30 deg) z across the folds and y, so u = sin(s) sin(pi y) + s y solves
# -lap_S u = (1 + pi^2) sin(s) sin(pi y) with its own values on the outline.
name: folded-plate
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
  h: 0.05
problem:
  source: (1 + pi^2) * sin(x + 0.5773502691896258 * z) * sin(pi * y)
  exact: sin(x + 0.5773502691896258 * z) * sin(pi * y) + (x + 0.5773502691896258 * z) * y
  boundary:
    - {curves: [low.u_min, low.v_min, low.v_max, ramp.v_min, ramp.v_max, high.u_max, high.v_min, high.v_max], type: dirichlet, value: exact}

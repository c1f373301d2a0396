# A trimmed NURBS patch with a hole and Dirichlet data: a quarter of the unit cylinder
# (rational quadratic along the arc, linear along the axis), with a circular hole cut in its
# parameters. The cylinder is intrinsically flat: in the angle phi and the height z the
# Laplace-Beltrami operator is u_phiphi + u_zz, so u = x z + y^2 has f = x z + 2 (y^2 - x^2).
name: trimmed-panel
geometry:
  surfaces:
    - id: quarter
      type: nurbs
      degree: [2, 1]
      points:
        - [[1, 0, 0], [1, 1, 0], [0, 1, 0]]
        - [[1, 0, 1], [1, 1, 1], [0, 1, 1]]
      weights:
        - [1, 0.7071067811865476, 1]
        - [1, 0.7071067811865476, 1]
  patches:
    - id: panel
      surface: quarter
      sides: {}
      curves:
        - {id: hole, type: circle, center: [0.5, 0.5], radius: 0.2}
      loops: [[hole]]
metric:
  h: 0.05
problem:
  source: x * z + 2 * (y^2 - x^2)
  exact: x * z + y^2
  boundary:
    - {curves: [panel.u_min, panel.u_max, panel.v_min, panel.v_max, panel.hole], type: dirichlet, value: exact}

# The trimmed NURBS panel of trimmed-panel.yaml (a quarter of the unit cylinder with a hole)
# with all three kinds of condition: Dirichlet on three sides, a Neumann flux out of the
# hole and a Robin condition k du/dn + 2 u = g on the fourth side, n the outward conormal
# (tangent to the surface, normal to the curve). u = x z + y^2, f = x z + 2 (y^2 - x^2);
# `value: exact` takes u, k du/dn or k du/dn + alpha u of the exact solution.
name: panel-flux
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
    - {curves: [panel.u_max, panel.v_min, panel.v_max], type: dirichlet, value: exact}
    - {curves: [panel.hole], type: neumann, value: exact}
    - {curves: [panel.u_min], type: robin, alpha: 2, value: exact}

# The paper's corner with plane faces: a roof over the square [-1, 1]^2 of four plane
# patches, z = 0.4 - 0.3 (|x| + |y|), meeting at four ridges (folds of 32 degrees) and at
# the apex (0, 0, 0.4), where the faces' angles add up to 341 degrees (a cone point). The
# faces are plane and contain the apex, so the distance r from it in space is the distance
# on the roof, and u = cos(2 r) solves -lap_S u = 4 cos(2 r) + 4 sin(2 r) / (2 r) (the terms
# 1e-300 give sin(t) / t its limit 1 at the apex).
name: folded-roof
geometry:
  surfaces:
    - {id: q0, type: bilinear, corners: [[0, 0, 0.4], [1, 0, 0.1], [1, 1, -0.2], [0, 1, 0.1]]}
    - {id: q1, type: bilinear, corners: [[0, 0, 0.4], [0, 1, 0.1], [-1, 1, -0.2], [-1, 0, 0.1]]}
    - {id: q2, type: bilinear, corners: [[0, 0, 0.4], [-1, 0, 0.1], [-1, -1, -0.2], [0, -1, 0.1]]}
    - {id: q3, type: bilinear, corners: [[0, 0, 0.4], [0, -1, 0.1], [1, -1, -0.2], [1, 0, 0.1]]}
  patches:
    - {id: p0, surface: q0, sides: {v_min: ridge_e, u_min: ridge_n}}
    - {id: p1, surface: q1, sides: {v_min: ridge_n, u_min: ridge_w}}
    - {id: p2, surface: q2, sides: {v_min: ridge_w, u_min: ridge_s}}
    - {id: p3, surface: q3, sides: {v_min: ridge_s, u_min: ridge_e}}
metric:
  h: 0.05
problem:
  source: 4 * cos(2 * sqrt(x^2 + y^2 + (z - 0.4)^2)) + 4 * sin(2 * sqrt(x^2 + y^2 + (z - 0.4)^2) + 1e-300) / (2 * sqrt(x^2 + y^2 + (z - 0.4)^2) + 1e-300)
  exact: cos(2 * sqrt(x^2 + y^2 + (z - 0.4)^2))
  boundary:
    - {curves: [p0.u_max, p0.v_max, p1.u_max, p1.v_max, p2.u_max, p2.v_max, p3.u_max, p3.v_max], type: dirichlet, value: exact}

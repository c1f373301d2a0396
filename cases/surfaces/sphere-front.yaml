# Adaptation on a surface: a steep front on the unit sphere along the circle x . q = 0.3,
# q = (0.48, 0.6, 0.64), u = F(w) = atan(50 (w - 0.3)) with w = x . q. On the unit sphere
# grad_S w = q - w x, |grad_S w|^2 = 1 - w^2 and lap_S w = -2 w (w is a spherical harmonic of
# degree 1), so -lap_S u = -F''(w) (1 - w^2) + 2 w F'(w) with F' = 50 / (1 + 2500 (w - 0.3)^2)
# and F'' = -2 50^3 (w - 0.3) / (1 + 2500 (w - 0.3)^2)^2. The mean of u is fixed.
name: sphere-front
geometry:
  surfaces:
    - {id: north, type: sphere, center: [0, 0, 0], radius: 1, latitudes: [0, 90]}
    - {id: south, type: sphere, center: [0, 0, 0], radius: 1, latitudes: [-90, 0]}
  patches:
    - {id: n, surface: north, pole: v_max, sides: {u_min: seam_n, u_max: seam_n, v_min: equator}}
    - {id: s, surface: south, pole: v_min, sides: {u_min: seam_s, u_max: seam_s, v_max: equator}}
metric:
  h: 0.2
problem:
  source: 250000 * (0.48*x + 0.6*y + 0.64*z - 0.3) * (1 - (0.48*x + 0.6*y + 0.64*z)^2) / (1 + 2500 * (0.48*x + 0.6*y + 0.64*z - 0.3)^2)^2 + 100 * (0.48*x + 0.6*y + 0.64*z) / (1 + 2500 * (0.48*x + 0.6*y + 0.64*z - 0.3)^2)
  exact: atan(50 * (0.48*x + 0.6*y + 0.64*z - 0.3))
adapt:
  levels: 8
  max_points: 200000

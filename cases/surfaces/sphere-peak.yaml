# Adaptation on a surface: a peak on the unit sphere, u = exp(-2 a s) with
# s = 1 - x . p, p = (0, 0.6, 0.8) on the sphere and a = 50 (so |x - p|^2 = 2 s and u is the
# Gaussian exp(-a |x - p|^2) restricted to the sphere). On the unit sphere
# lap_S u = lap u - u_rr - 2 u_r, which gives f = -lap_S u = (4 a + 4 a^2 s^2 - 8 a^2 s - 4 a s) u.
# The sphere is closed: the mean of u is fixed to the exact solution's.
name: sphere-peak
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
  source: (200 + 10000 * (1 - 0.6*y - 0.8*z)^2 - 20000 * (1 - 0.6*y - 0.8*z) - 200 * (1 - 0.6*y - 0.8*z)) * exp(-100 * (1 - 0.6*y - 0.8*z))
  exact: exp(-100 * (1 - 0.6*y - 0.8*z))
adapt:
  levels: 7
  max_points: 100000

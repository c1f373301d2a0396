# A curved fold: the cylinder rho = 1, 0 <= z <= 1 and the cone from (rho, z) = (1, 1) to
# (0.5, 1.5) meet along the circle z = 1 at 45 degrees. With s the meridian arc length
# (s = z on the cylinder, s = 1 + sqrt(2) (z - 1) on the cone), rho(s) the radius and
# u = cos(pi (s - 1)) cos(phi): lap_S u = (g'' + rho'/rho g' - g / rho^2) cos(phi) with
# g = cos(pi (s - 1)); g'(1) = 0, so u and its conormal derivative are continuous across
# the fold and f = -lap_S u is too ((1 + pi^2) cos(phi) on the fold from both sides).
name: curved-fold
geometry:
  surfaces:
    - {id: cyl, type: cylinder, radius: 1, heights: [0, 1]}
    - {id: cone, type: revolution, profile: {type: line, from: [1, 1], to: [0.5, 1.5]}}
  patches:
    - {id: cyl, surface: cyl, sides: {u_min: seam_c, u_max: seam_c, v_max: fold}}
    - {id: cone, surface: cone, sides: {u_min: seam_k, u_max: seam_k, v_min: fold}}
metric:
  h: 0.05
problem:
  source: "z < 1 ? (1 + pi^2) * cos(pi * (z - 1)) * x : (pi^2 * cos(pi * sqrt(2) * (z - 1)) - pi * sin(pi * sqrt(2) * (z - 1)) / (sqrt(2) * (2 - z)) + cos(pi * sqrt(2) * (z - 1)) / (2 - z)^2) * x / (2 - z)"
  exact: "z < 1 ? cos(pi * (z - 1)) * x : cos(pi * sqrt(2) * (z - 1)) * x / (2 - z)"
  boundary:
    - {curves: [cyl.v_min, cone.v_max], type: dirichlet, value: exact}

# The Laplace-Beltrami operator on a torus (radii R = 1 about the z axis, r = 0.4): one patch
# of a surface of revolution whose profile is a circle, closed by two seams (the profile's
# start and the sweep's start). In the torus angles (phi about the axis, theta about the
# tube), with rho = sqrt(x^2 + y^2) = R + r cos(theta):
#   -lap_S (y / rho) = y / rho^3,   -lap_S z = z (2 rho - R) / (r^2 rho).
# Closed and without reaction, so the mean of u is fixed to the exact solution's.
name: torus
geometry:
  surfaces:
    - {id: torus, type: revolution, profile: {type: circle, center: [1, 0], radius: 0.4}}
  patches:
    - {id: torus, surface: torus, sides: {u_min: sweep_seam, u_max: sweep_seam, v_min: tube_seam, v_max: tube_seam}}
metric:
  h: 0.08
problem:
  source: y / (x^2 + y^2)^1.5 + z * (2 * sqrt(x^2 + y^2) - 1) / (0.16 * sqrt(x^2 + y^2))
  exact: y / sqrt(x^2 + y^2) + z

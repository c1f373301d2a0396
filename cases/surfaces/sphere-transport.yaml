# Convection-diffusion on the unit sphere: solid-body rotation about the z axis,
# a = (-y, x, 0) (tangent to the sphere), diffusion k = 0.01, so the cell Peclet number is
# about 2 at h = 0.05 and the streamline stabilisation is active. With u = x y z + 2 x + 1:
# -k lap_S u = k (12 x y z + 4 x) and a . grad_S u = du/dphi = (x^2 - y^2) z - 2 y.
# Closed and without reaction: the mean of u is fixed to the exact solution's.
name: sphere-transport
geometry:
  surfaces:
    - {id: north, type: sphere, center: [0, 0, 0], radius: 1, latitudes: [0, 90]}
    - {id: south, type: sphere, center: [0, 0, 0], radius: 1, latitudes: [-90, 0]}
  patches:
    - {id: n, surface: north, pole: v_max, sides: {u_min: seam_n, u_max: seam_n, v_min: equator}}
    - {id: s, surface: south, pole: v_min, sides: {u_min: seam_s, u_max: seam_s, v_max: equator}}
metric:
  h: 0.05
problem:
  pde: convection_diffusion
  diffusion: 0.01
  velocity: [-y, x, 0]
  source: 0.01 * (12 * x * y * z + 4 * x) + (x^2 - y^2) * z - 2 * y
  exact: x * y * z + 2 * x + 1

# The Laplace-Beltrami operator on the unit sphere, made of two patches: the northern and
# the southern hemisphere, each with its pole (generated through the secondary map) and its
# own seam, sharing the equator. Spherical harmonics are eigenfunctions: a harmonic
# polynomial of degree l restricted to the sphere has -lap_S Y = l (l + 1) Y, so
# u = x y z (l = 3) + 2 x (l = 1) + 1 has f = 12 x y z + 4 x. The sphere is closed and has no
# reaction: u is defined up to a constant, fixed by the mean of the exact solution.
name: sphere
geometry:
  surfaces:
    - {id: north, type: sphere, center: [0, 0, 0], radius: 1, latitudes: [0, 90]}
    - {id: south, type: sphere, center: [0, 0, 0], radius: 1, latitudes: [-90, 0]}
  patches:
    - {id: n, surface: north, pole: v_max, sides: {u_min: seam_n, u_max: seam_n, v_min: equator}}
    - {id: s, surface: south, pole: v_min, sides: {u_min: seam_s, u_max: seam_s, v_max: equator}}
metric:
  h: 0.1
problem:
  source: 12 * x * y * z + 4 * x
  exact: x * y * z + 2 * x + 1

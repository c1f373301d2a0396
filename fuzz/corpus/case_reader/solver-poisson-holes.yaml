# Poisson on a plate with two circular holes (curved boundaries), mixed conditions:
# Dirichlet on the outer boundary, Neumann (k du/dn of the exact solution) on the holes.
# Manufactured solution u = sin(2x) cos(y) + x y, f = -Laplace(u) = 5 sin(2x) cos(y).
# Sample run:  mfp solve cases/solver/poisson-holes.yaml
name: poisson-holes
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [2, 0], [2, 1], [0, 1]], closed: true}
    - {id: hole1, type: circle, center: [0.5, 0.5], radius: 0.2}
    - {id: hole2, type: circle, center: [1.4, 0.5], radius: 0.25}
  loops:
    - [outer]
    - [hole1]
    - [hole2]
metric:
  h: 0.02
problem:
  pde: poisson
  diffusion: 1
  source: "5*sin(2*x)*cos(y)"
  exact: "sin(2*x)*cos(y) + x*y"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
    - {curves: [hole1, hole2], type: neumann, value: exact}
output:
  dir: out/poisson-holes

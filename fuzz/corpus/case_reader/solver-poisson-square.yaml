# Poisson on the unit square with the manufactured solution u = sin(pi x) sin(pi y).
# Sample run:  mfp solve cases/solver/poisson-square.yaml
name: poisson-square
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.02
problem:
  pde: poisson
  source: "2*pi^2*sin(pi*x)*sin(pi*y)"
  exact: "sin(pi*x)*sin(pi*y)"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
solver:
  stencil_size: 12
  basis: quadratic
  linear_solver: auto
output:
  dir: out/poisson-square

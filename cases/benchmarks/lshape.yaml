# Mitchell's L-shaped domain benchmark: -Laplace(u) = 0 on (-1,1)^2 minus (0,1)x(-1,0),
# u = r^(2/3) sin(2 theta / 3), theta in [0, 3 pi / 2] from the positive x axis; Dirichlet
# data from u. The re-entrant corner at the origin makes the gradient singular.
# Sample run:  mfp adapt cases/benchmarks/lshape.yaml
name: lshape
geometry:
  curves:
    - {id: outer, type: polyline, points: [[-1, -1], [0, -1], [0, 0], [1, 0], [1, 1], [-1, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.1
problem:
  pde: poisson
  source: "0"
  exact: "(x^2 + y^2)^(1/3) * sin(2/3 * (atan2(y, x) < 0 ? atan2(y, x) + 2*pi : atan2(y, x)))"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
output:
  dir: out/lshape

# Mitchell's peak (cases/benchmarks/peak.yaml) ten times sharper, alpha = 10000:
# -Laplace(u) = f on (0,1)^2, u = exp(-10000 ((x-0.5)^2 + (y-0.5)^2)), Dirichlet data from u.
# Sample run:  mfp adapt bench/problems/peak-10000.yaml
name: peak-10000
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: poisson
  source: "40000*exp(-10000*((x-0.5)^2 + (y-0.5)^2))*(1 - 10000*((x-0.5)^2 + (y-0.5)^2))"
  exact: "exp(-10000*((x-0.5)^2 + (y-0.5)^2))"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
output:
  dir: out/peak-10000

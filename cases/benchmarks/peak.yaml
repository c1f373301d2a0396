# Mitchell's "peak" benchmark (Applied Mathematics and Computation 220, 2013):
# -Laplace(u) = f on (0,1)^2, u = exp(-1000 ((x-0.5)^2 + (y-0.5)^2)), Dirichlet data from u.
# Sample run:  mfp adapt cases/benchmarks/peak.yaml
name: peak
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: poisson
  source: "4000*exp(-1000*((x-0.5)^2 + (y-0.5)^2))*(1 - 1000*((x-0.5)^2 + (y-0.5)^2))"
  exact: "exp(-1000*((x-0.5)^2 + (y-0.5)^2))"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
output:
  dir: out/peak

# Mitchell's smooth control case: u = 2^40 x^10 (1-x)^10 y^10 (1-y)^10 on (0,1)^2,
# f = -Laplace(u) = -2^40 (g''(x) g(y) + g(x) g''(y)), g(s) = s^10 (1-s)^10,
# g''(s) = 90 s^8 (1-s)^10 - 200 s^9 (1-s)^9 + 90 s^10 (1-s)^8.
# Sample run:  mfp adapt cases/benchmarks/analytic.yaml
name: analytic
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: poisson
  source: "-1099511627776*((90*x^8*(1-x)^10 - 200*x^9*(1-x)^9 + 90*x^10*(1-x)^8)*y^10*(1-y)^10 + x^10*(1-x)^10*(90*y^8*(1-y)^10 - 200*y^9*(1-y)^9 + 90*y^10*(1-y)^8))"
  exact: "1099511627776*x^10*(1-x)^10*y^10*(1-y)^10"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
output:
  dir: out/analytic

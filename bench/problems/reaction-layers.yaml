# unseen: -Laplace u + 900 u = f, boundary layers of width 1/30 at x = 1 and y = 1
name: reaction-layers
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: poisson
  reaction: 900
  source: "902*sin(x + y)"
  exact: "exp(30*x - 30) + exp(30*y - 30) + sin(x + y)"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000

# outside the suite (session 22): a wave front about (0.5, -0.2), radius 0.6, alpha = 50
name: front-50
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: poisson
  source: "2*50^3*(sqrt((x - 0.5)^2 + (y + 0.2)^2) - 0.6) / (1 + 50^2*(sqrt((x - 0.5)^2 + (y + 0.2)^2) - 0.6)^2)^2 - 50 / (sqrt((x - 0.5)^2 + (y + 0.2)^2) * (1 + 50^2*(sqrt((x - 0.5)^2 + (y + 0.2)^2) - 0.6)^2))"
  exact: "atan(50 * (sqrt((x - 0.5)^2 + (y + 0.2)^2) - 0.6))"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
output:
  dir: out/front-50

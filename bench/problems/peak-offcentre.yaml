# outside the suite (session 22): a peak of alpha = 3000 at (0.3, 0.7)
name: peak-offcentre
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: poisson
  source: "12000*exp(-3000*((x-0.3)^2 + (y-0.7)^2))*(1 - 3000*((x-0.3)^2 + (y-0.7)^2))"
  exact: "exp(-3000*((x-0.3)^2 + (y-0.7)^2))"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
output:
  dir: out/peak-offcentre

# unseen: two peaks of widths 0.03 and 0.1
name: two-peaks
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: poisson
  diffusion: 1
  source: "-(120 - 200*y)^2*exp(-100*(x - 7/10)^2 - 100*(y - 3/5)^2) - (140 - 200*x)^2*exp(-100*(x - 7/10)^2 - 100*(y - 3/5)^2) - (600 - 2000*x)^2*exp(-1000*(x - 3/10)^2 - 1000*(y - 3/10)^2) - (600 - 2000*y)^2*exp(-1000*(x - 3/10)^2 - 1000*(y - 3/10)^2) + 400*exp(-100*(x - 7/10)^2 - 100*(y - 3/5)^2) + 4000*exp(-1000*(x - 3/10)^2 - 1000*(y - 3/10)^2)"
  exact: "exp(-100*(x - 7/10)^2 - 100*(y - 3/5)^2) + exp(-1000*(x - 3/10)^2 - 1000*(y - 3/10)^2)"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000

# unseen: a peak next to a hole with a Robin condition (du/dn + u = g) on the hole
name: robin-hole-peak
geometry:
  curves:
    - {id: outer, type: polyline, points: [[-1, -1], [1, -1], [1, 1], [-1, 1]], closed: true}
    - {id: hole, type: circle, center: [0, 0], radius: 0.3}
  loops:
    - [outer]
    - [hole]
metric:
  h: 0.1
problem:
  pde: poisson
  source: "400*(-400*y^2 - (20*x - 9)^2 + 2)*exp(-200*y^2 - (20*x - 9)^2/2)"
  exact: "exp(-200*y^2 - 200*(x - 9/20)^2)"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
    - {curves: [hole], type: robin, alpha: "1", value: exact}
adapt:
  levels: 8
  max_points: 60000

# unseen: -0.01 Laplace u + (1, 0.5).grad u = f, an inclined interior layer, a hole
name: inclined-layer-hole
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
    - {id: hole, type: circle, center: [0.6, 0.75], radius: 0.1}
  loops:
    - [outer]
    - [hole]
metric:
  h: 0.05
problem:
  pde: convection_diffusion
  diffusion: 0.01
  velocity: [1, 0.5]
  source: "5*(-232*x + 580*y + 25*(4*x - 10*y + 3)^2 - 173)/(25*(4*x - 10*y + 3)^2 + 1)^2"
  exact: "-atan(20*x - 50*y + 15)"
  boundary:
    - {curves: [outer, hole], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000

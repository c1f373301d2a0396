# unseen: -0.001 Laplace u + (1, 0.4).grad u = f, a layer of width 0.005 exactly along the flow
name: along-flow-layer
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: convection_diffusion
  diffusion: 1/1000
  velocity: ["1", "2/5"]
  source: "2*(-12800*x + 32000*y - 9600)/(25*((80*x - 200*y + 60)^2 + 1)^2) - (32000*x - 80000*y + 24000)/(5*((80*x - 200*y + 60)^2 + 1)^2)"
  exact: "-atan(80*x - 200*y + 60)"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000

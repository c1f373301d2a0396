# unseen: -Laplace u + 2500 u = f on the unit disc, a layer of width 1/50 along the circle
name: disc-reaction-layer
geometry:
  curves:
    - {id: outer, type: circle, center: [0, 0], radius: 1}
  loops:
    - [outer]
metric:
  h: 0.1
problem:
  pde: poisson
  diffusion: 1
  reaction: 2500
  source: "-2500*x^2*(x*y/2 + 1)*exp(50*sqrt(x^2 + y^2) - 50)/(x^2 + y^2) + 50*x^2*(x*y/2 + 1)*exp(50*sqrt(x^2 + y^2) - 50)/(x^2 + y^2)^(3/2) - 100*x*y*exp(50*sqrt(x^2 + y^2) - 50)/sqrt(x^2 + y^2) - 2500*y^2*(x*y/2 + 1)*exp(50*sqrt(x^2 + y^2) - 50)/(x^2 + y^2) + 50*y^2*(x*y/2 + 1)*exp(50*sqrt(x^2 + y^2) - 50)/(x^2 + y^2)^(3/2) + 2500*(x*y/2 + 1)*exp(50*sqrt(x^2 + y^2) - 50) - 100*(x*y/2 + 1)*exp(50*sqrt(x^2 + y^2) - 50)/sqrt(x^2 + y^2)"
  exact: "(x*y/2 + 1)*exp(50*sqrt(x^2 + y^2) - 50)"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000

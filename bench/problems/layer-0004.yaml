# outside the suite (session 22): -0.004 Laplace u + (2, 1).grad u = f, boundary layers at x = 1 and y = 1
name: layer-0004
geometry:
  curves:
    - {id: outer, type: polyline, points: [[-1, -1], [1, -1], [1, 1], [-1, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.1
problem:
  pde: convection_diffusion
  diffusion: 0.004
  velocity: [2, 1]
  source: "-0.004*(((-62500*exp(-(1-x)*250))*(1-exp(-(1-y)*250)) + (1-exp(-(1-x)*250))*(-62500*exp(-(1-y)*250)))*cos(pi*(x+y)) - 2*pi*sin(pi*(x+y))*((-250*exp(-(1-x)*250))*(1-exp(-(1-y)*250)) + (1-exp(-(1-x)*250))*(-250*exp(-(1-y)*250))) - 2*pi^2*(1-exp(-(1-x)*250))*(1-exp(-(1-y)*250))*cos(pi*(x+y))) + 2*((-250*exp(-(1-x)*250))*(1-exp(-(1-y)*250))*cos(pi*(x+y)) - pi*(1-exp(-(1-x)*250))*(1-exp(-(1-y)*250))*sin(pi*(x+y))) + ((1-exp(-(1-x)*250))*(-250*exp(-(1-y)*250))*cos(pi*(x+y)) - pi*(1-exp(-(1-x)*250))*(1-exp(-(1-y)*250))*sin(pi*(x+y)))"
  exact: "(1-exp(-(1-x)*250))*(1-exp(-(1-y)*250))*cos(pi*(x+y))"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
output:
  dir: out/layer-0004

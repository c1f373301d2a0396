# unseen: variable diffusion k = 1 + 0.9 sin(4 pi x) sin(4 pi y), off-centre peak
name: var-diffusion
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: poisson
  diffusion: "9*sin(4*pi*x)*sin(4*pi*y)/10 + 1"
  source: "2*((50 - 100*(10*x - 3)^2)*(9*sin(4*pi*x)*sin(4*pi*y) + 10) + (50 - 400*(5*y - 3)^2)*(9*sin(4*pi*x)*sin(4*pi*y) + 10) - 9*pi*(-200*x + y*exp((10*x - 3)^2 + 4*(5*y - 3)^2) + 60)*sin(4*pi*y)*cos(4*pi*x) - 9*pi*(x*exp((10*x - 3)^2 + 4*(5*y - 3)^2) - 200*y + 120)*sin(4*pi*x)*cos(4*pi*y))*exp(-(10*x - 3)^2 - 4*(5*y - 3)^2)/5"
  exact: "x*y + exp(-100*(x - 3/10)^2 - 100*(y - 3/5)^2)"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000

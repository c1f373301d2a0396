# The Eriksson-Johnson problem, eps = 0.05: -eps Laplace(u) + u_x = 0 on (0,1)^2,
# u = (exp(r1 (x - 1)) - exp(r2 (x - 1))) / (exp(-r1) - exp(-r2)) sin(pi y) with
# r1,2 = (-1 +- sqrt(1 + 4 eps^2 pi^2)) / (-2 eps): an outflow layer of width eps at x = 1.
# Dirichlet data from u.
# Sample run:  mfp adapt bench/problems/ej-005.yaml --baseline
name: ej-005
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: convection_diffusion
  diffusion: 0.05
  velocity: [1, 0]
  source: "0"
  exact: "(exp((-1 + sqrt(1 + 4*0.05^2*pi^2))/(-2*0.05)*(x - 1)) - exp((-1 - sqrt(1 + 4*0.05^2*pi^2))/(-2*0.05)*(x - 1))) / (exp(-(-1 + sqrt(1 + 4*0.05^2*pi^2))/(-2*0.05)) - exp(-(-1 - sqrt(1 + 4*0.05^2*pi^2))/(-2*0.05))) * sin(pi*y)"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
output:
  dir: out/ej-005

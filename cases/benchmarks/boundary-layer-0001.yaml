# Mitchell's boundary-layer benchmark, eps = 0.001: -eps Laplace(u) + 2 u_x + u_y = f on (-1,1)^2,
# u = (1 - exp(-(1-x)/eps)) (1 - exp(-(1-y)/eps)) cos(pi (x+y)), Dirichlet data from u;
# layers of width about 0.001 at x = 1 and y = 1 (the thinnest of the suite); f is
# -eps Laplace(u) + 2 u_x + u_y written out.
# Sample run:  mfp adapt cases/benchmarks/boundary-layer-0001.yaml
name: boundary-layer-0001
geometry:
  curves:
    - {id: outer, type: polyline, points: [[-1, -1], [1, -1], [1, 1], [-1, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.1
problem:
  pde: convection_diffusion
  diffusion: 0.001
  velocity: [2, 1]
  source: "-0.001*(((-1000000*exp(-(1-x)*1000))*(1-exp(-(1-y)*1000)) + (1-exp(-(1-x)*1000))*(-1000000*exp(-(1-y)*1000)))*cos(pi*(x+y)) - 2*pi*sin(pi*(x+y))*((-1000*exp(-(1-x)*1000))*(1-exp(-(1-y)*1000)) + (1-exp(-(1-x)*1000))*(-1000*exp(-(1-y)*1000))) - 2*pi^2*(1-exp(-(1-x)*1000))*(1-exp(-(1-y)*1000))*cos(pi*(x+y))) + 2*((-1000*exp(-(1-x)*1000))*(1-exp(-(1-y)*1000))*cos(pi*(x+y)) - pi*(1-exp(-(1-x)*1000))*(1-exp(-(1-y)*1000))*sin(pi*(x+y))) + ((1-exp(-(1-x)*1000))*(-1000*exp(-(1-y)*1000))*cos(pi*(x+y)) - pi*(1-exp(-(1-x)*1000))*(1-exp(-(1-y)*1000))*sin(pi*(x+y)))"
  exact: "(1-exp(-(1-x)*1000))*(1-exp(-(1-y)*1000))*cos(pi*(x+y))"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
output:
  dir: out/boundary-layer-0001

# Convection-diffusion with boundary layers at x = 1 and y = 1 (eps = 0.01):
#   -eps Laplace(u) + u_x + u_y = v(x) + v(y),  u = v(x) v(y),
#   v(s) = s - (exp((s-1)/eps) - exp(-1/eps)) / (1 - exp(-1/eps)),
# on an anisotropic cloud that resolves the layers: fine across each layer (0.002),
# coarse along it and away from it (0.05).
# Sample run:  mfp solve cases/solver/convection-layer.yaml
name: convection-layer
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  tensor:
    m11: "1/min(0.05, 0.002 + 0.15*(1-x))^2"
    m12: "0"
    m22: "1/min(0.05, 0.002 + 0.15*(1-y))^2"
problem:
  pde: convection_diffusion
  diffusion: 0.01
  velocity: [1, 1]
  source: "(x - (exp((x-1)/0.01) - exp(-100))/(1 - exp(-100))) + (y - (exp((y-1)/0.01) - exp(-100))/(1 - exp(-100)))"
  exact: "(x - (exp((x-1)/0.01) - exp(-100))/(1 - exp(-100))) * (y - (exp((y-1)/0.01) - exp(-100))/(1 - exp(-100)))"
  boundary:
    - {curves: [outer], type: dirichlet, value: "0"}
output:
  dir: out/convection-layer

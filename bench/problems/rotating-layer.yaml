# unseen: -0.005 Laplace u + (-y, x).grad u = f, a circular interior layer along the flow
name: rotating-layer
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0.1, 0.1], [1, 0.1], [1, 1], [0.1, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: convection_diffusion
  diffusion: 0.005
  velocity: ["-y", "x"]
  source: "(2*(x^2 + y^2)^(5/2)*(625*(2*sqrt(x^2 + y^2) - 1)^2 + 1)*(100*x*y - 2*y*(50*x + sqrt(x^2 + y^2)*(625*(2*sqrt(x^2 + y^2) - 1)^2 + 1)) - 1) + (x^2 + y^2)^(5/2)*(625*(2*sqrt(x^2 + y^2) - 1)^2 + 1) + 2500*(x^2 + y^2)^3*(2*sqrt(x^2 + y^2) - 1))/(4*(x^2 + y^2)^3*(625*(2*sqrt(x^2 + y^2) - 1)^2 + 1)^2)"
  exact: "x + atan(50*sqrt(x^2 + y^2) - 25)"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000

# Mitchell's "peak" benchmark (Applied Mathematics and Computation 220, 2013):
# -Laplace(u) = f on (0,1)^2, u = exp(-1000 ((x-0.5)^2 + (y-0.5)^2)), Dirichlet data from u.
# Sample run:  mfp adapt cases/benchmarks/peak.yaml
name: peak
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.05
problem:
  pde: poisson
  source: "4000*exp(-1000*((x-0.5)^2 + (y-0.5)^2))*(1 - 1000*((x-0.5)^2 + (y-0.5)^2))"
  exact: "exp(-1000*((x-0.5)^2 + (y-0.5)^2))"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
  # The peak's error is global (pollution from the flanks): the L1-optimal scaling spreads
  # the points more evenly than the default lp = 4 and reaches a lower max error
  # (docs/adapt.md, "Choosing lp").
  lp: 1
  # The metric from third (and fourth) derivatives, the error of the solver's quadratic
  # basis: the Hessian leaves the inflection ring r = 0.022 coarse (u'' = 0 there), where the
  # error is largest. Isotropic: on this round peak the stretched clouds cost the collocation
  # more accuracy than they save points (docs/adapt.md, "Choosing the metric's order").
  metric_order: 3
  anisotropic: false
  # The estimate's operator: quartic on 50-node stencils. The default cubic one is biased
  # high at the peak's top (effectivity up to 5); the quartic one is within 1.2 to 1.6
  # (docs/adapt.md, "The error estimate").
  estimate_basis: quartic
  estimate_stencil: 50
output:
  dir: out/peak

# Mitchell's multiple difficulties benchmark: -Laplace(u) = f on the L-shaped domain (-1,1)^2
# minus (0,1)x(-1,0), u the sum of four difficulties:
#   the re-entrant corner at the origin, r^(2/3) sin(2 theta / 3), theta in [0, 3 pi / 2];
#   a peak exp(-1000 |(x, y) - (sqrt(5)/4, -1/4)|^2);
#   a wave front atan(200 (r_W - 3/4)), r_W = |(x, y) - (0, -3/4)|;
#   a boundary layer exp(-(1 + y) / 0.01) along y = -1.
# f = -Laplace(u): 0 for the corner term, (4000 - 4 1000^2 rho^2) exp(-1000 rho^2) for the
# peak (rho its distance), 2 200^3 s / d^2 - 200 / (r_W d) for the front (s = r_W - 3/4,
# d = 1 + 200^2 s^2), and -exp(-(1 + y) / 0.01) / 0.01^2 for the layer; Dirichlet data from u.
# The front's source is infinite at its centre (0, -3/4), a point of the Dirichlet side x = 0.
# Sample run:  mfp adapt cases/benchmarks/multiple-difficulties.yaml --baseline
name: multiple-difficulties
geometry:
  curves:
    - {id: outer, type: polyline, points: [[-1, -1], [0, -1], [0, 0], [1, 0], [1, 1], [-1, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.1
problem:
  pde: poisson
  source: "(4000 - 4000000*((x - sqrt(5)/4)^2 + (y + 1/4)^2)) * exp(-1000*((x - sqrt(5)/4)^2 + (y + 1/4)^2)) + 2*200^3*(sqrt(x^2 + (y + 3/4)^2) - 3/4) / (1 + 200^2*(sqrt(x^2 + (y + 3/4)^2) - 3/4)^2)^2 - 200 / (sqrt(x^2 + (y + 3/4)^2) * (1 + 200^2*(sqrt(x^2 + (y + 3/4)^2) - 3/4)^2)) - exp(-(1 + y)/0.01) / 0.01^2"
  exact: "(x^2 + y^2)^(1/3) * sin(2/3 * (atan2(y, x) < 0 ? atan2(y, x) + 2*pi : atan2(y, x))) + exp(-1000*((x - sqrt(5)/4)^2 + (y + 1/4)^2)) + atan(200*(sqrt(x^2 + (y + 3/4)^2) - 3/4)) + exp(-(1 + y)/0.01)"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
output:
  dir: out/multiple-difficulties

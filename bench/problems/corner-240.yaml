# outside the suite (session 22): a corner of 240 degrees, u = r^0.75 sin(0.75 theta) + x y
name: corner-240
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [-1, 1], [-1, -1], [-0.5773502691896258, -1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.1
problem:
  pde: poisson
  source: "0"
  exact: "(x^2 + y^2)^(0.375) * sin(0.75 * (atan2(y, x) < 0 ? atan2(y, x) + 2*pi : atan2(y, x))) + x*y"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
adapt:
  levels: 8
  max_points: 60000
output:
  dir: out/corner-240

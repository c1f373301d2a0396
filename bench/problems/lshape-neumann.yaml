# unseen: the L-shape with Neumann conditions on the re-entrant edges, u = r^(2/3) cos(2 theta / 3)
name: lshape-neumann
geometry:
  curves:
    - {id: re1, type: line, from: [0, 0], to: [1, 0]}
    - {id: outer, type: polyline, points: [[1, 0], [1, 1], [-1, 1], [-1, -1], [0, -1]]}
    - {id: re2, type: line, from: [0, -1], to: [0, 0]}
  loops:
    - [re1, outer, re2]
metric:
  h: 0.1
problem:
  pde: poisson
  source: "0"
  exact: "(x^2+y^2)^(1/3)*cos(2/3*(atan2(y,x) < 0 ? atan2(y,x) + 2*pi : atan2(y,x)))"
  boundary:
    - {curves: [outer], type: dirichlet, value: exact}
    - {curves: [re1, re2], type: neumann, value: "0"}
adapt:
  levels: 8
  max_points: 60000

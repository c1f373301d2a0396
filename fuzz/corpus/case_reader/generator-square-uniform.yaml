# The unit square with a uniform isotropic spacing: the simplest case.
# Sample run:  mfp generate cases/generator/square-uniform.yaml
name: square-uniform
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true}
  loops:
    - [outer]
metric:
  h: 0.02
output:
  dir: out/square-uniform

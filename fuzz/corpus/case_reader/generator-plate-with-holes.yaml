# A 2 x 1 plate with two circular holes and a graded isotropic spacing, finest at the
# holes. Sample run:  mfp generate cases/generator/plate-with-holes.yaml
name: plate-with-holes
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [2, 0], [2, 1], [0, 1]], closed: true}
    - {id: hole1, type: circle, center: [0.5, 0.5], radius: 0.2}
    - {id: hole2, type: circle, center: [1.4, 0.5], radius: 0.25}
  loops:
    - [outer]
    - [hole1]
    - [hole2]
metric:
  # Distance-graded: 0.012 at the holes growing to about 0.06 far away.
  h: "min(0.06, 0.012 + 0.12*min(abs(sqrt((x-0.5)^2+(y-0.5)^2)-0.2), abs(sqrt((x-1.4)^2+(y-0.5)^2)-0.25)))"
generator:
  refinements: 1
  smoothing_sweeps: 4
output:
  dir: out/plate-with-holes

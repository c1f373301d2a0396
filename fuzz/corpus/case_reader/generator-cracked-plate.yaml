# A square plate with an edge crack from the middle of its left side to its centre; the
# spacing is refined towards the crack tip. The crack is seen from both sides.
# Sample run:  mfp generate cases/generator/cracked-plate.yaml
name: cracked-plate
geometry:
  curves:
    - {id: outer, type: polyline, points: [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0.5]], closed: true}
    - {id: crack, type: line, from: [0, 0.5], to: [0.5, 0.5]}
  loops:
    - [outer]
  cracks: [crack]
metric:
  h: "min(0.05, 0.004 + 0.1*sqrt((x-0.5)^2 + (y-0.5)^2))"
output:
  dir: out/cracked-plate

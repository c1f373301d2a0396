# An anisotropic boundary-layer cloud over a wall at y = 0: spacing 0.002 across the wall
# growing away from it, 0.04 along it (stretching ratio 20 at the wall).
# Sample run:  mfp generate cases/generator/boundary-layer.yaml
name: boundary-layer
geometry:
  curves:
    - {id: wall, type: line, from: [0, 0], to: [1, 0]}
    - {id: outflow, type: line, from: [1, 0], to: [1, 0.5]}
    - {id: top, type: line, from: [1, 0.5], to: [0, 0.5]}
    - {id: inflow, type: line, from: [0, 0.5], to: [0, 0]}
  loops:
    - [wall, outflow, top, inflow]
metric:
  spacing: {h1: "0.04", h2: "min(0.04, 0.002 + 0.2*y)", angle: "0"}
output:
  dir: out/boundary-layer

# An analogue of the paper's Example 1 (jet fighter): a planform drawn with NURBS curves
# (a rational nose, straight wing and tail edges), a canopy opening (an exact NURBS
# ellipse) and two openings in the wings, with an anisotropic metric that is stretched
# along the fuselage and finest on its axis.
# Sample run:  mfp generate cases/generator/fighter.yaml
name: fighter
geometry:
  curves:
    - {id: nose_upper, type: nurbs, degree: 2, points: [[0, 0], [0.3, 0.55], [2, 0.7]], weights: [1, 0.8, 1]}
    - id: upper
      type: polyline
      points: [[2, 0.7], [5.5, 3.8], [6.5, 3.8], [7, 1.1], [8.6, 1.0], [9.6, 2.3], [10.3, 2.3], [10.1, 0.6], [10.4, 0]]
    - id: lower
      type: polyline
      points: [[10.4, 0], [10.1, -0.6], [10.3, -2.3], [9.6, -2.3], [8.6, -1.0], [7, -1.1], [6.5, -3.8], [5.5, -3.8], [2, -0.7]]
    - {id: nose_lower, type: nurbs, degree: 2, points: [[2, -0.7], [0.3, -0.55], [0, 0]], weights: [1, 0.8, 1]}
    - id: canopy
      type: nurbs
      degree: 2
      points: [[3, 0], [3, 0.25], [2.3, 0.25], [1.6, 0.25], [1.6, 0], [1.6, -0.25], [2.3, -0.25], [3, -0.25], [3, 0]]
      weights: [1, 0.7071067811865476, 1, 0.7071067811865476, 1, 0.7071067811865476, 1, 0.7071067811865476, 1]
      knots: [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]
    - {id: bay_left, type: circle, center: [5.8, 2.2], radius: 0.35}
    - {id: bay_right, type: circle, center: [5.8, -2.2], radius: 0.35}
  loops:
    - [nose_upper, upper, lower, nose_lower]
    - [canopy]
    - [bay_left]
    - [bay_right]
metric:
  # h1 along the fuselage (angle 0), h2 across it: stretching up to 3.5 on the axis.
  spacing: {h1: "0.15", h2: "min(0.15, 0.04 + 0.05*abs(y))", angle: "0"}
generator:
  refinements: 1
output:
  dir: out/fighter

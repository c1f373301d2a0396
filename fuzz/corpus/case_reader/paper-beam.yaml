# The paper's Example 6 analogue: a T-beam of three patches with a branching edge. The
# flange (z = 0) is two patches, left and right of x = 0; the web (x = 0) hangs below and
# has two openings. The junction line x = z = 0 is one model edge shared by all three
# patches (a T-junction). The spacing is finest along the junction.
name: beam
geometry:
  surfaces:
    - {id: flange_left, type: plane, origin: [-1, 0, 0], u_axis: [1, 0, 0], v_axis: [0, 4, 0]}
    - {id: flange_right, type: plane, origin: [0, 0, 0], u_axis: [1, 0, 0], v_axis: [0, 4, 0]}
    - {id: web, type: plane, origin: [0, 0, -1.2], u_axis: [0, 0, 1.2], v_axis: [0, 4, 0]}
  patches:
    - {id: left, surface: flange_left, sides: {u_max: junction}}
    - {id: right, surface: flange_right, sides: {u_min: junction}}
    - id: web
      surface: web
      sides: {u_max: junction}
      curves:
        - {id: opening1, type: circle, center: [0.45, 0.3], radius: 0.12}
        - {id: opening2, type: circle, center: [0.45, 0.7], radius: 0.12}
      loops: [[opening1], [opening2]]
metric:
  h: 0.03 + 0.08 * sqrt(x^2 + z^2)

# The paper's Example 7 analogue: an engine-like part of eight patches. A cylinder block
# (two half cylinders with an opening each, joined along two seams) closed by a top cap
# and a bottom cap with an opening; a pipe (two half cylinders) stands on the top cap and
# ends in a flange (two half annuli). Every curve shared by two patches is one model edge:
# the cylinder's top and bottom circles (arcs on the caps, straight sides on the
# cylinders), the seams, the pipe's foot (a hole of the top cap) and the flange's inner
# circle. The spacing is finest where the pipe meets the cap.
name: engine
geometry:
  surfaces:
    - {id: block_a, type: cylinder, radius: 1, angles: [0, 180], heights: [0, 2.5]}
    - {id: block_b, type: cylinder, radius: 1, angles: [180, 360], heights: [0, 2.5]}
    - {id: top, type: plane, origin: [-1, -1, 2.5], u_axis: [2, 0, 0], v_axis: [0, 2, 0]}
    - {id: bottom, type: plane, origin: [-1, -1, 0], u_axis: [2, 0, 0], v_axis: [0, 2, 0]}
    - {id: pipe_a, type: cylinder, center: [0.3, 0, 2.5], radius: 0.35, angles: [0, 180], heights: [0, 1]}
    - {id: pipe_b, type: cylinder, center: [0.3, 0, 2.5], radius: 0.35, angles: [180, 360], heights: [0, 1]}
    - {id: flange, type: plane, origin: [-0.3, -0.6, 3.5], u_axis: [1.2, 0, 0], v_axis: [0, 1.2, 0]}
  patches:
    - id: block_a
      surface: block_a
      sides: {u_min: seam_east, u_max: seam_west, v_min: bottom_a, v_max: top_a}
      curves:
        - {id: port, type: circle, center: [0.5, 0.35], radius: 0.1}
      loops: [[port]]
    - id: block_b
      surface: block_b
      sides: {u_min: seam_west, u_max: seam_east, v_min: bottom_b, v_max: top_b}
      curves:
        - {id: port, type: circle, center: [0.5, 0.35], radius: 0.1}
      loops: [[port]]
    - id: top
      surface: top
      curves:
        - {id: rim_a, type: arc, center: [0.5, 0.5], radius: 0.5, start_angle: 0, end_angle: 180, edge: top_a}
        - {id: rim_b, type: arc, center: [0.5, 0.5], radius: 0.5, start_angle: 180, end_angle: 360, edge: top_b}
        - {id: foot_a, type: arc, center: [0.65, 0.5], radius: 0.175, start_angle: 0, end_angle: 180, edge: foot_a}
        - {id: foot_b, type: arc, center: [0.65, 0.5], radius: 0.175, start_angle: 180, end_angle: 360, edge: foot_b}
      loops: [[rim_a, rim_b], [foot_a, foot_b]]
    - id: bottom
      surface: bottom
      curves:
        - {id: rim_a, type: arc, center: [0.5, 0.5], radius: 0.5, start_angle: 0, end_angle: 180, edge: bottom_a}
        - {id: rim_b, type: arc, center: [0.5, 0.5], radius: 0.5, start_angle: 180, end_angle: 360, edge: bottom_b}
        - {id: drain, type: circle, center: [0.5, 0.5], radius: 0.15}
      loops: [[rim_a, rim_b], [drain]]
    - {id: pipe_a, surface: pipe_a, sides: {u_min: pipe_seam_east, u_max: pipe_seam_west, v_min: foot_a, v_max: lip_a}}
    - {id: pipe_b, surface: pipe_b, sides: {u_min: pipe_seam_west, u_max: pipe_seam_east, v_min: foot_b, v_max: lip_b}}
    - id: flange_a
      surface: flange
      curves:
        - {id: outer, type: arc, center: [0.5, 0.5], radius: 0.5, start_angle: 0, end_angle: 180}
        - {id: cut_west, type: line, from: [0, 0.5], to: [0.2083333333333333, 0.5], edge: flange_cut_west}
        - {id: inner, type: arc, center: [0.5, 0.5], radius: 0.2916666666666667, start_angle: 0, end_angle: 180, edge: lip_a}
        - {id: cut_east, type: line, from: [0.7916666666666667, 0.5], to: [1, 0.5], edge: flange_cut_east}
      loops: [[outer, cut_west, -inner, cut_east]]
    - id: flange_b
      surface: flange
      curves:
        - {id: outer, type: arc, center: [0.5, 0.5], radius: 0.5, start_angle: 180, end_angle: 360}
        - {id: cut_east, type: line, from: [1, 0.5], to: [0.7916666666666667, 0.5], edge: flange_cut_east}
        - {id: inner, type: arc, center: [0.5, 0.5], radius: 0.2916666666666667, start_angle: 180, end_angle: 360, edge: lip_b}
        - {id: cut_west, type: line, from: [0.2083333333333333, 0.5], to: [0, 0.5], edge: flange_cut_west}
      loops: [[outer, cut_east, -inner, cut_west]]
metric:
  h: min(0.12, 0.035 + 0.08 * abs(sqrt((x - 0.3)^2 + y^2) - 0.35) + 0.08 * abs(z - 2.5))

# An analogue of the paper's Example 2 (logo): a rounded plate with many openings (the
# letters M, F, P as polygons and ten round holes) and a uniform isotropic spacing.
# Sample run:  mfp generate cases/generator/logo.yaml
name: logo
geometry:
  curves:
    - {id: bottom, type: line, from: [0.4, 0], to: [5.6, 0]}
    - {id: corner_br, type: arc, center: [5.6, 0.4], radius: 0.4, start_angle: 270, end_angle: 360}
    - {id: right, type: line, from: [6, 0.4], to: [6, 2.6]}
    - {id: corner_tr, type: arc, center: [5.6, 2.6], radius: 0.4, start_angle: 0, end_angle: 90}
    - {id: top, type: line, from: [5.6, 3], to: [0.4, 3]}
    - {id: corner_tl, type: arc, center: [0.4, 2.6], radius: 0.4, start_angle: 90, end_angle: 180}
    - {id: left, type: line, from: [0, 2.6], to: [0, 0.4]}
    - {id: corner_bl, type: arc, center: [0.4, 0.4], radius: 0.4, start_angle: 180, end_angle: 270}
    - {id: letter_m, type: polyline, points: [[0.5, 0.6], [0.8, 0.6], [0.8, 1.7], [1.15, 1.1], [1.5, 1.7], [1.5, 0.6], [1.8, 0.6], [1.8, 2.4], [1.5, 2.4], [1.15, 1.75], [0.8, 2.4], [0.5, 2.4]], closed: true}
    - {id: letter_f, type: polyline, points: [[2.3, 0.6], [2.6, 0.6], [2.6, 1.3], [3.3, 1.3], [3.3, 1.6], [2.6, 1.6], [2.6, 2.1], [3.5, 2.1], [3.5, 2.4], [2.3, 2.4]], closed: true}
    - {id: letter_p, type: polyline, points: [[4, 0.6], [4.3, 0.6], [4.3, 1.3], [5, 1.3], [5.3, 1.6], [5.3, 2.1], [5, 2.4], [4, 2.4]], closed: true}
    - {id: dot0, type: circle, center: [0.9, 2.72], radius: 0.1}
    - {id: dot1, type: circle, center: [1.95, 2.72], radius: 0.1}
    - {id: dot2, type: circle, center: [3, 2.72], radius: 0.1}
    - {id: dot3, type: circle, center: [4.05, 2.72], radius: 0.1}
    - {id: dot4, type: circle, center: [5.1, 2.72], radius: 0.1}
    - {id: pin0, type: circle, center: [0.75, 0.3], radius: 0.08}
    - {id: pin1, type: circle, center: [1.85, 0.3], radius: 0.08}
    - {id: pin2, type: circle, center: [2.95, 0.3], radius: 0.08}
    - {id: pin3, type: circle, center: [4.05, 0.3], radius: 0.08}
    - {id: pin4, type: circle, center: [5.15, 0.3], radius: 0.08}
  loops:
    - [bottom, corner_br, right, corner_tr, top, corner_tl, left, corner_bl]
    - [letter_m]
    - [letter_f]
    - [letter_p]
    - [dot0]
    - [dot1]
    - [dot2]
    - [dot3]
    - [dot4]
    - [pin0]
    - [pin1]
    - [pin2]
    - [pin3]
    - [pin4]
metric:
  h: 0.03
output:
  dir: out/logo

# The paper's Example 4 analogue: four patches meeting at a corner. A roof over the square
# [-1, 1]^2 with its apex at (0, 0, 0.4), made of four bilinear (doubly curved) patches;
# each ridge from the apex is a model edge shared by two patches, and the apex is one
# control point shared by all four. The spacing grows away from the apex.
name: corner
geometry:
  surfaces:
    - {id: q0, type: bilinear, corners: [[0, 0, 0.4], [1, 0, 0.1], [1, 1, 0], [0, 1, 0.1]]}
    - {id: q1, type: bilinear, corners: [[0, 0, 0.4], [0, 1, 0.1], [-1, 1, 0], [-1, 0, 0.1]]}
    - {id: q2, type: bilinear, corners: [[0, 0, 0.4], [-1, 0, 0.1], [-1, -1, 0], [0, -1, 0.1]]}
    - {id: q3, type: bilinear, corners: [[0, 0, 0.4], [0, -1, 0.1], [1, -1, 0], [1, 0, 0.1]]}
  patches:
    - {id: p0, surface: q0, sides: {v_min: ridge_e, u_min: ridge_n}}
    - {id: p1, surface: q1, sides: {v_min: ridge_n, u_min: ridge_w}}
    - {id: p2, surface: q2, sides: {v_min: ridge_w, u_min: ridge_s}}
    - {id: p3, surface: q3, sides: {v_min: ridge_s, u_min: ridge_e}}
metric:
  h: 0.025 + 0.1 * sqrt(x^2 + y^2 + (z - 0.4)^2)

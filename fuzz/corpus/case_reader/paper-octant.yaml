# The paper's Example 5 analogue: one eighth of a sphere (x, y, z >= 0) with a crack line and
# an anisotropic metric. The octant's vertex (0, 0, 1) is a pole (secondary map); the
# crack runs across the patch, given as a line in (u, v). The metric is given in 3D: spacing
# 0.03 along z and 0.1 across, so the cloud is stretched along the equator and turns
# isotropic towards the pole, where z is the surface normal.
name: octant
geometry:
  surfaces:
    - {id: sphere, type: sphere, center: [0, 0, 0], radius: 1, longitudes: [0, 90], latitudes: [0, 90]}
  patches:
    - id: octant
      surface: sphere
      pole: v_max
      sides: {}
      curves:
        - {id: crack, type: line, from: [0.25, 0.2], to: [0.7, 0.55]}
      cracks: [crack]
metric:
  tensor: {m11: 100, m22: 100, m33: 1111.1}

# A multi-patch model with shared edges: the unit sphere as eight patches, four longitude
# sectors of each hemisphere. Every patch has a pole (four patches meet at each pole), the
# sectors share meridians and the hemispheres share the four quarters of the equator, so
# stencils cross twelve model edges. The graded spacing puts those edges in the fine and the
# coarse part alike. The solution is that of sphere.yaml: u = x y z + 2 x + 1,
# f = 12 x y z + 4 x (spherical harmonics of degrees 3, 1, 0), its mean fixed.
name: sphere-patches
geometry:
  surfaces:
    - {id: n0, type: sphere, center: [0, 0, 0], radius: 1, longitudes: [0, 90], latitudes: [0, 90]}
    - {id: s0, type: sphere, center: [0, 0, 0], radius: 1, longitudes: [0, 90], latitudes: [-90, 0]}
    - {id: n1, type: sphere, center: [0, 0, 0], radius: 1, longitudes: [90, 180], latitudes: [0, 90]}
    - {id: s1, type: sphere, center: [0, 0, 0], radius: 1, longitudes: [90, 180], latitudes: [-90, 0]}
    - {id: n2, type: sphere, center: [0, 0, 0], radius: 1, longitudes: [180, 270], latitudes: [0, 90]}
    - {id: s2, type: sphere, center: [0, 0, 0], radius: 1, longitudes: [180, 270], latitudes: [-90, 0]}
    - {id: n3, type: sphere, center: [0, 0, 0], radius: 1, longitudes: [270, 360], latitudes: [0, 90]}
    - {id: s3, type: sphere, center: [0, 0, 0], radius: 1, longitudes: [270, 360], latitudes: [-90, 0]}
  patches:
    - {id: n0, surface: n0, pole: v_max, sides: {u_min: north_0, u_max: north_90, v_min: equator_0}}
    - {id: s0, surface: s0, pole: v_min, sides: {u_min: south_0, u_max: south_90, v_max: equator_0}}
    - {id: n1, surface: n1, pole: v_max, sides: {u_min: north_90, u_max: north_180, v_min: equator_1}}
    - {id: s1, surface: s1, pole: v_min, sides: {u_min: south_90, u_max: south_180, v_max: equator_1}}
    - {id: n2, surface: n2, pole: v_max, sides: {u_min: north_180, u_max: north_270, v_min: equator_2}}
    - {id: s2, surface: s2, pole: v_min, sides: {u_min: south_180, u_max: south_270, v_max: equator_2}}
    - {id: n3, surface: n3, pole: v_max, sides: {u_min: north_270, u_max: north_0, v_min: equator_3}}
    - {id: s3, surface: s3, pole: v_min, sides: {u_min: south_270, u_max: south_0, v_max: equator_3}}
metric:
  h: 0.07 + 0.03 * x
problem:
  source: 12 * x * y * z + 4 * x
  exact: x * y * z + 2 * x + 1

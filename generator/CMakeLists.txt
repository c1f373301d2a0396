add_library(mfp_generator
  src/geometry/bspline_basis.cpp
  src/geometry/nurbs_curve.cpp
  src/geometry/surface.cpp
  src/geometry/domain.cpp
  src/boundary.cpp
  src/work_cloud.cpp
  src/offsetting.cpp
  src/deletion.cpp
  src/insertion.cpp
  src/smoothing.cpp
  src/connectivity.cpp
  src/generator.cpp
  src/surface_model.cpp)
target_include_directories(mfp_generator PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mfp_generator PUBLIC mfp_core PRIVATE OpenMP::OpenMP_CXX)
mfp_set_warnings(mfp_generator)

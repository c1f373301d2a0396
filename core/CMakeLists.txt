add_library(mfp_core
  src/allocator.cpp
  src/background_csv.cpp
  src/error.cpp
  src/metric.cpp
  src/medit.cpp
  src/metric_field.cpp
  src/point_cloud.cpp
  src/point_index.cpp
  src/predicates.cpp
  src/segment_index.cpp
  src/timer.cpp)
# <mfp/version.hpp>: mfp::version() from the project's version.
configure_file(version/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/mfp/version.hpp @ONLY)
target_include_directories(mfp_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                       $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
target_link_libraries(mfp_core PUBLIC Eigen3::Eigen PRIVATE nanoflann::nanoflann OpenMP::OpenMP_CXX)
mfp_set_warnings(mfp_core)

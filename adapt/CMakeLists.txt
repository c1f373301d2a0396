find_package(Ceres REQUIRED)
add_library(mfp_adapt
  src/estimate.cpp
  src/loop.cpp
  src/metric_fit.cpp
  src/metric_ops.cpp)
target_include_directories(mfp_adapt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mfp_adapt PUBLIC mfp_solver mfp_generator mfp_core PRIVATE Ceres::ceres OpenMP::OpenMP_CXX)
mfp_set_warnings(mfp_adapt)

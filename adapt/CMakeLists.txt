# mfp_adapt_types: adapt's options header (options.hpp), for modules that fill it without
# linking Ceres (the case reader).
add_library(mfp_adapt_types INTERFACE)
target_include_directories(mfp_adapt_types INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(mfp_adapt_types INTERFACE mfp_solver_types mfp_core)

find_package(Ceres REQUIRED)
add_library(mfp_adapt
  src/estimate.cpp
  src/loop.cpp
  src/metric_fit.cpp
  src/metric_ops.cpp
  src/next_metrics.cpp)
target_include_directories(mfp_adapt PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(mfp_adapt PUBLIC mfp_adapt_types mfp_solver mfp_generator mfp_core PRIVATE Ceres::ceres OpenMP::OpenMP_CXX)
mfp_set_warnings(mfp_adapt)

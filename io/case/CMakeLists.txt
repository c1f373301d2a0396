# Case files: the YAML reader (yaml-cpp, with file:line:column errors), expressions
# (muparser), metric and problem specifications, into plain option structs. It uses the
# solver's and adapt's headers of plain structs only (mfp_solver_types, mfp_adapt_types):
# reading a case links neither Ceres nor a linear solver.
add_library(mfp_case
  src/case_reader.cpp
  src/expression.cpp
  src/generate.cpp
  src/geometry_reader.cpp
  src/metric_spec.cpp
  src/problem_spec.cpp
  src/yaml_util.cpp)
target_include_directories(mfp_case PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mfp_case PUBLIC mfp_adapt_types mfp_solver_types mfp_generator mfp_core
                               PRIVATE yaml-cpp muparser::muparser OpenMP::OpenMP_CXX)
mfp_set_warnings(mfp_case)

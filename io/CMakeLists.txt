find_package(nlohmann_json REQUIRED)
add_library(mfp_io
  src/adapt_output.cpp
  src/case_reader.cpp
  src/expression.cpp
  src/geometry_reader.cpp
  src/metric_spec.cpp
  src/plot.cpp
  src/problem_spec.cpp
  src/writers.cpp
  src/yaml_util.cpp)
target_include_directories(mfp_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mfp_io PUBLIC mfp_adapt mfp_solver mfp_generator mfp_core nlohmann_json::nlohmann_json
                             PRIVATE yaml-cpp muparser::muparser)
mfp_set_warnings(mfp_io)

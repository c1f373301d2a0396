include(GoogleTest)

function(mfp_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE mfp_io mfp_generator mfp_core GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generator/src)
  target_compile_definitions(${name} PRIVATE MFP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             MFP_BINARY="$<TARGET_FILE:mfp>")
  mfp_set_test_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

mfp_test(core_test
  unit/core/metric_test.cpp
  unit/core/predicates_test.cpp
  unit/core/point_index_test.cpp
  unit/core/segment_index_test.cpp
  unit/core/background_mesh_test.cpp)

mfp_test(generator_test
  unit/generator/nurbs_curve_test.cpp
  unit/generator/domain_test.cpp
  unit/generator/boundary_test.cpp
  unit/generator/phases_test.cpp
  unit/generator/connectivity_test.cpp
  unit/generator/surface_test.cpp)

mfp_test(io_test
  unit/io/expression_test.cpp
  unit/io/case_reader_test.cpp
  unit/io/writers_test.cpp)

mfp_test(e2e_test
  e2e/cases_test.cpp
  e2e/cli_test.cpp
  e2e/reliability_test.cpp
  e2e/benchmarks_test.cpp
  e2e/robustness_test.cpp
  e2e/solver_test.cpp
  e2e/surface_cases_test.cpp)
target_link_libraries(e2e_test PRIVATE mfp_solver)
add_dependencies(e2e_test mfp)

mfp_test(solver_test
  unit/solver/shape_functions_test.cpp)
target_link_libraries(solver_test PRIVATE mfp_solver)

mfp_test(adapt_test
  unit/adapt/metric_ops_test.cpp
  unit/adapt/estimate_test.cpp)
target_link_libraries(adapt_test PRIVATE mfp_adapt mfp_solver)

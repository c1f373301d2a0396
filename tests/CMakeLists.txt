include(GoogleTest)

# mfp_test(NAME LINKS target... SOURCES file...): each test program links only the modules
# it tests.
function(mfp_test name)
  cmake_parse_arguments(T "" "" "LINKS;SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LINKS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generator/src)
  target_compile_definitions(${name} PRIVATE MFP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             MFP_BINARY="$<TARGET_FILE:mfp>")
  mfp_set_test_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

mfp_test(core_test LINKS mfp_core OpenMP::OpenMP_CXX SOURCES
  unit/core/metric_test.cpp
  unit/core/predicates_test.cpp
  unit/core/point_index_test.cpp
  unit/core/segment_index_test.cpp
  unit/core/background_mesh_test.cpp
  unit/core/medit_test.cpp
  unit/core/allocator_test.cpp
  unit/core/parallel_test.cpp)

mfp_test(generator_test LINKS mfp_generator OpenMP::OpenMP_CXX SOURCES
  unit/generator/nurbs_curve_test.cpp
  unit/generator/domain_test.cpp
  unit/generator/boundary_test.cpp
  unit/generator/phases_test.cpp
  unit/generator/connectivity_test.cpp
  unit/generator/surface_test.cpp)

mfp_test(case_test LINKS mfp_case SOURCES
  unit/case/expression_test.cpp
  unit/case/case_reader_test.cpp)
# Reading a case, and writing results, link neither Ceres nor a linear solver (UMFPACK):
# the test programs' shared libraries say so.
foreach(t case_test output_test)
  add_test(NAME ${t}.links_neither_ceres_nor_umfpack
           COMMAND sh -c "ldd \"$1\" | grep -E 'libceres|libumfpack|libcholmod' && exit 1 || exit 0" sh $<TARGET_FILE:${t}>)
endforeach()

mfp_test(benchmark_sources_test LINKS mfp_case SOURCES
  e2e/benchmark_sources_test.cpp)

find_package(ZLIB REQUIRED)
mfp_test(output_test LINKS mfp_output ZLIB::ZLIB SOURCES
  unit/output/writers_test.cpp
  unit/output/run_folder_test.cpp
  unit/output/triangulate_test.cpp)

mfp_test(e2e_test LINKS mfp_io mfp_solver mfp_generator mfp_core SOURCES
  e2e/cases_test.cpp
  e2e/cli_test.cpp
  e2e/reliability_test.cpp
  e2e/benchmarks_test.cpp
  e2e/mpi_test.cpp
  e2e/robustness_test.cpp
  e2e/solver_test.cpp
  e2e/surface_cases_test.cpp
  e2e/surface_solver_test.cpp)
add_dependencies(e2e_test mfp)

mfp_test(solver_test LINKS mfp_solver SOURCES
  unit/solver/shape_functions_test.cpp
  unit/solver/source_test.cpp
  unit/solver/corner_singularities_test.cpp)
target_include_directories(solver_test PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)

mfp_test(adapt_test LINKS mfp_adapt SOURCES
  unit/adapt/metric_ops_test.cpp
  unit/adapt/estimate_test.cpp
  unit/adapt/next_metrics_test.cpp
  unit/adapt/loop_test.cpp)

# The Python module (python/), by pytest with Debian's python3.
if(MFP_PYTHON)
  add_test(NAME python.pytest COMMAND ${MFP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 600 ENVIRONMENT
                       "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MFP_BINARY=$<TARGET_FILE:mfp>;MFP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

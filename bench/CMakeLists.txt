add_executable(generator_bench generator_bench.cpp bench_main.cpp)
target_link_libraries(generator_bench PRIVATE mfp_generator mfp_core benchmark::benchmark)
mfp_set_warnings(generator_bench)

add_executable(solver_bench solver_bench.cpp bench_main.cpp)
target_link_libraries(solver_bench PRIVATE mfp_solver mfp_generator mfp_core benchmark::benchmark)
mfp_set_warnings(solver_bench)

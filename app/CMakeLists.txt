add_executable(mfp main.cpp generate_command.cpp adapt_command.cpp bench_command.cpp)
target_link_libraries(mfp PRIVATE mfp_io mfp_adapt mfp_solver mfp_generator mfp_core CLI11::CLI11 spdlog::spdlog OpenMP::OpenMP_CXX)
mfp_set_warnings(mfp)

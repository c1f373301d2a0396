# The commands (generate, solve, adapt, bench, compare), for the command line and the Python
# module (python/, which runs mfp adapt's folders through adapt_run).
add_library(mfp_commands STATIC generate_command.cpp adapt_command.cpp bench_command.cpp)
target_link_libraries(mfp_commands PUBLIC mfp_io mfp_adapt mfp_solver mfp_generator mfp_core spdlog::spdlog PRIVATE OpenMP::OpenMP_CXX)
mfp_set_warnings(mfp_commands)
add_executable(mfp main.cpp)
target_link_libraries(mfp PRIVATE mfp_commands mfp_io mfp_adapt mfp_solver mfp_generator mfp_core CLI11::CLI11 spdlog::spdlog OpenMP::OpenMP_CXX)
mfp_set_warnings(mfp)

# Output files: cloud.csv, VTU, SVG, summary.json, plots, and the files of an adaptive
# run (level folders, convergence.csv, report.html, the run folder). It uses the result
# types of the solver and adapt (headers only: mfp_solver_types, mfp_adapt_types), so
# writing links neither Ceres nor UMFPACK either.
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)  # cloud.vtu's compressed arrays
find_package(CGAL REQUIRED)  # the triangulation of a cloud (triangulate.cpp)
add_library(mfp_output
  src/adapt_output.cpp
  src/plot.cpp
  src/run_folder.cpp
  src/triangulate.cpp
  src/writers.cpp)
target_include_directories(mfp_output PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(mfp_output PUBLIC mfp_adapt_types mfp_solver_types mfp_generator mfp_core nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB CGAL::CGAL OpenMP::OpenMP_CXX)
mfp_set_warnings(mfp_output)

# `cmake --install build --prefix P`: mfp's libraries, headers and a CMake package, so that
# another project's find_package(mfp) gives the targets mfp::core, mfp::generator,
# mfp::solver, mfp::adapt, mfp::io and mfp::mfp (all of them, with <mfp/mfp.hpp>).
# The libraries are static: mfpConfig.cmake finds the libraries they use (Eigen, Ceres,
# yaml-cpp, muparser, nanoflann, OpenMP, nlohmann_json, SuiteSparse's UMFPACK, PETSc, MPI).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(mfp_all INTERFACE)
target_include_directories(mfp_all INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(mfp_all INTERFACE mfp_io mfp_adapt mfp_solver mfp_generator mfp_core)

set(_mfp_exported mfp_core mfp_generator mfp_solver_types mfp_solver mfp_adapt_types mfp_adapt mfp_case mfp_output mfp_io mfp_all)
set_target_properties(mfp_core PROPERTIES EXPORT_NAME core)
set_target_properties(mfp_generator PROPERTIES EXPORT_NAME generator)
set_target_properties(mfp_solver_types PROPERTIES EXPORT_NAME solver_types)
set_target_properties(mfp_solver PROPERTIES EXPORT_NAME solver)
set_target_properties(mfp_adapt_types PROPERTIES EXPORT_NAME adapt_types)
set_target_properties(mfp_adapt PROPERTIES EXPORT_NAME adapt)
set_target_properties(mfp_case PROPERTIES EXPORT_NAME case)
set_target_properties(mfp_output PROPERTIES EXPORT_NAME output)
set_target_properties(mfp_io PROPERTIES EXPORT_NAME io)
set_target_properties(mfp_all PROPERTIES EXPORT_NAME mfp)
foreach(t IN LISTS _mfp_exported)
  target_include_directories(${t} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endforeach()

install(TARGETS ${_mfp_exported} EXPORT mfpTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS mfp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})  # the command line
foreach(dir core generator solver adapt io/case io/output)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/core/include/mfp/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mfp)

set(_mfp_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/mfp)
install(EXPORT mfpTargets NAMESPACE mfp:: DESTINATION ${_mfp_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mfpConfig.cmake.in ${PROJECT_BINARY_DIR}/mfpConfig.cmake
                              INSTALL_DESTINATION ${_mfp_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mfpConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mfpConfig.cmake ${PROJECT_BINARY_DIR}/mfpConfigVersion.cmake DESTINATION ${_mfp_cmake_dir})

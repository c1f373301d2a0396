# mfp_solver_types: the solver's headers of plain structs (options.hpp, problem.hpp), for
# modules that fill them without linking the solver (the case reader).
add_library(mfp_solver_types INTERFACE)
target_include_directories(mfp_solver_types INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(mfp_solver_types INTERFACE mfp_core)

find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(mfp_solver
  src/linear_solver.cpp
  src/shape_functions.cpp
  src/solver.cpp
  src/corner_singularities.cpp
  src/source.cpp
  src/stencil.cpp)
target_include_directories(mfp_solver PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> PRIVATE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(mfp_solver PUBLIC mfp_solver_types mfp_core PRIVATE OpenMP::OpenMP_CXX nanoflann::nanoflann ${UMFPACK_LIBRARY} ${CHOLMOD_LIBRARY})
if(MFP_PETSC)
  # PETSc (Debian petsc-dev: with hypre, MUMPS and Open MPI) for solver.linear_solver: petsc
  # and runs across processes.
  target_sources(mfp_solver PRIVATE src/petsc_solver.cpp)
  target_link_libraries(mfp_solver PRIVATE PkgConfig::PETSC MPI::MPI_CXX)
  target_compile_definitions(mfp_solver_types INTERFACE MFP_HAVE_PETSC)
else()
  target_sources(mfp_solver PRIVATE src/no_petsc.cpp)
endif()
mfp_set_warnings(mfp_solver)

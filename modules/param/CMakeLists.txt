# recto_param: sparse solvers over a triangle mesh (LSCM, ARAP, harmonic and direction fields,
# constrained Poisson inversion, locally injective solve, distortion metrics).
# SuiteSparse 5.x on Debian ships no CMake config, so CHOLMOD is found by hand.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
foreach(lib amd camd colamd ccolamd)
  string(TOUPPER ${lib} upper)
  find_library(${upper}_LIBRARY ${lib} REQUIRED)
endforeach()
if(NOT TARGET recto_cholmod)
  add_library(recto_cholmod INTERFACE)
  target_include_directories(recto_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(recto_cholmod INTERFACE ${CHOLMOD_LIBRARY} ${AMD_LIBRARY} ${CAMD_LIBRARY}
                        ${COLAMD_LIBRARY} ${CCOLAMD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
endif()

recto_add_module(param
  SOURCES src/sparse_cholesky.cpp src/two_domain_cholesky.cpp src/constraint_elimination.cpp src/mesh_checks.cpp
          src/triangle_frames.cpp src/patch.cpp src/lscm.cpp src/arap.cpp src/harmonic.cpp
          src/direction_field.cpp src/flat_system.cpp src/poisson.cpp src/injective.cpp src/distortion.cpp
  PUBLIC_DEPS recto::mesh Eigen3::Eigen
  PRIVATE_DEPS recto_cholmod)

add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(capture)
add_subdirectory(reconstruct)
add_subdirectory(quality)
# Modules under construction join the build as soon as their folder exists, unless listed in
# RECTO_DISABLED_MODULES (for building the rest while one is half-written).
set(RECTO_DISABLED_MODULES "" CACHE STRING "Optional modules to leave out, e.g. param;synth")
# In dependency order: restore builds on param.
foreach(module param synth restore)
  if(module STREQUAL "restore" AND NOT TARGET recto_param)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST RECTO_DISABLED_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()

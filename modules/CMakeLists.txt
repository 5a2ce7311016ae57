add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(capture)
# Modules under construction join the build as soon as their folder exists.
foreach(module param synth)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# Benchmarks: run by hand (see bench/README.md), never as tests.
if(RECTO_BUILD_TESTS)
  add_executable(bench_import import_bench.cpp)
  target_link_libraries(bench_import PRIVATE recto::db recto_testsupport)
  recto_target_defaults(bench_import)
endif()

foreach(module param synth)
  if(TARGET recto_${module} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(reconstruct)

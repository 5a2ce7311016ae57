# bench_restore: the restoration's first solve, one-line edit + re-solve and 600 DPI raster on
# a ~50k-triangle synthetic folio (see README.md). Built with the tests, run by hand.
if(RECTO_BUILD_TESTS AND TARGET recto_synth)
  add_executable(bench_restore restore_bench.cpp)
  target_link_libraries(bench_restore PRIVATE recto::restore recto::synth)
  recto_target_defaults(bench_restore)
endif()
# Issue 7's metric table on a folio written by `recto-cli synth` (README.md).
add_executable(bench_restore_eval restore_eval.cpp)
target_link_libraries(bench_restore_eval PRIVATE recto::restore)
recto_target_defaults(bench_restore_eval)

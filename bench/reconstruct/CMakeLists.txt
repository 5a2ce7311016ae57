# bench_dense: denseStereo with the true cameras of a synthetic folio, per-stage times, peak
# memory and accuracy against the true sheet (tests/reconstruct/dense_truth.h).
add_executable(bench_dense dense_bench.cpp)
target_include_directories(bench_dense PRIVATE ${PROJECT_SOURCE_DIR}/tests/reconstruct)
target_link_libraries(bench_dense PRIVATE recto::reconstruct)
recto_target_defaults(bench_dense)
# Issue 5's accuracy figures for a finished run against its synthetic folio's truth.
add_executable(bench_reconstruct_eval reconstruct_eval.cpp)
target_include_directories(bench_reconstruct_eval PRIVATE ${PROJECT_SOURCE_DIR}/tests/reconstruct)
target_link_libraries(bench_reconstruct_eval PRIVATE recto::reconstruct recto::quality recto::restore OpenImageIO::OpenImageIO)
recto_target_defaults(bench_reconstruct_eval)
# Meshing and clean-up again from a run's dense cloud, to compare their options on one cloud.
add_executable(bench_remesh remesh_bench.cpp)
target_link_libraries(bench_remesh PRIVATE recto::reconstruct)
recto_target_defaults(bench_remesh)
# The data-gap step again on a finished run's sheet: which holes it closes.
add_executable(bench_gaps gaps_bench.cpp)
target_link_libraries(bench_gaps PRIVATE recto::reconstruct)
recto_target_defaults(bench_gaps)
# Structure from motion alone, to compare its options over several runs.
add_executable(bench_sfm sfm_bench.cpp)
target_link_libraries(bench_sfm PRIVATE recto::reconstruct)
recto_target_defaults(bench_sfm)

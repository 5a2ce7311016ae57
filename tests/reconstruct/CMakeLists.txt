recto_add_test(reconstruct_camera_test SOURCES camera_test.cpp DEPS recto::reconstruct LABELS reconstruct)
recto_add_test(reconstruct_colmap_sfm_test SOURCES colmap_sfm_test.cpp DEPS recto::reconstruct recto::capture LABELS reconstruct TIMEOUT 900)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d)
recto_add_test(reconstruct_affine_features_test SOURCES affine_features_test.cpp
               DEPS recto::reconstruct opencv_core opencv_imgproc opencv_imgcodecs opencv_features2d LABELS reconstruct)
recto_add_test(reconstruct_checker_corners_test SOURCES checker_corners_test.cpp
               DEPS recto::reconstruct opencv_core opencv_imgcodecs LABELS reconstruct)
recto_add_test(reconstruct_colmap_database_test SOURCES colmap_database_test.cpp DEPS recto::reconstruct recto::db
               LABELS reconstruct)
recto_add_test(reconstruct_visibility_test SOURCES visibility_test.cpp DEPS recto::reconstruct LABELS reconstruct)
recto_add_test(reconstruct_texture_atlas_test SOURCES texture_atlas_test.cpp DEPS recto::reconstruct LABELS reconstruct)
if(TARGET recto_synth)
  recto_add_test(reconstruct_texture_truth_test SOURCES texture_truth_test.cpp
                 DEPS recto::reconstruct nlohmann_json::nlohmann_json LABELS reconstruct TIMEOUT 600)
  # The issue's full-size synthetic set, a few minutes: only with the "slow" label.
  add_test(NAME reconstruct_texture_truth_slow COMMAND reconstruct_texture_truth_test
           --gtest_filter=TextureTruth.DefaultSyntheticSetReachesTheIssueCorrelation)
  set_tests_properties(reconstruct_texture_truth_slow PROPERTIES TIMEOUT 1800 LABELS "reconstruct;slow"
    ENVIRONMENT "RECTO_SLOW_TESTS=1;RECTO_SHARED_DATA=${RECTO_SHARED_DATA_DIR};RECTO_CLI=$<TARGET_FILE:recto-cli>")
endif()
recto_add_test(reconstruct_dense_stereo_test SOURCES dense_stereo_test.cpp DEPS recto::reconstruct LABELS reconstruct)
if(TARGET recto_synth)
  recto_add_test(reconstruct_dense_truth_test SOURCES dense_truth_test.cpp DEPS recto::reconstruct recto::synth
                 LABELS reconstruct)
endif()
# Meshing, clean-up to the sheet and metric scale (issue 5, steps 3–5). The whole chain on a
# synthetic sheet and the checker on rendered photographs take minutes: "slow" label only.
recto_add_test(reconstruct_surface_mesher_test SOURCES surface_mesher_test.cpp DEPS recto::reconstruct
               LABELS reconstruct)
set_property(TEST reconstruct_surface_mesher_test APPEND PROPERTY ENVIRONMENT "GTEST_FILTER=-*Poisson*")
add_test(NAME reconstruct_surface_mesher_slow COMMAND reconstruct_surface_mesher_test --gtest_filter=*Poisson*)
set_tests_properties(reconstruct_surface_mesher_slow PROPERTIES TIMEOUT 1800 LABELS "reconstruct;slow")
if(TARGET recto_synth)
  recto_add_test(reconstruct_sheet_cleanup_test SOURCES sheet_cleanup_test.cpp
                 DEPS recto::reconstruct recto::synth nlohmann_json::nlohmann_json LABELS reconstruct)
  set_property(TEST reconstruct_sheet_cleanup_test APPEND PROPERTY ENVIRONMENT "GTEST_FILTER=SheetCleanup.*")
  add_test(NAME reconstruct_sheet_chain_slow COMMAND reconstruct_sheet_cleanup_test --gtest_filter=SheetChain.*)
  set_tests_properties(reconstruct_sheet_chain_slow PROPERTIES TIMEOUT 1800 LABELS "reconstruct;slow")
  recto_add_test(reconstruct_metric_scale_test SOURCES metric_scale_test.cpp
                 DEPS recto::reconstruct recto::synth nlohmann_json::nlohmann_json LABELS reconstruct)
  set_property(TEST reconstruct_metric_scale_test APPEND PROPERTY ENVIRONMENT "GTEST_FILTER=MetricScale.*")
  add_test(NAME reconstruct_metric_scale_slow COMMAND reconstruct_metric_scale_test --gtest_filter=CheckerFolio.*)
  set_tests_properties(reconstruct_metric_scale_slow PROPERTIES TIMEOUT 1800 LABELS "reconstruct;slow")
endif()
# Data gaps closed, burnt holes kept: on a synthetic folio's true sheet, cameras and photographs.
if(TARGET recto_synth)
  recto_add_test(reconstruct_sheet_gaps_test SOURCES sheet_gaps_test.cpp DEPS recto::reconstruct LABELS reconstruct
                 TIMEOUT 600)
endif()

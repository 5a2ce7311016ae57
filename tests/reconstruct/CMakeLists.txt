recto_add_test(reconstruct_camera_test SOURCES camera_test.cpp DEPS recto::reconstruct LABELS reconstruct)
recto_add_test(reconstruct_colmap_sfm_test SOURCES colmap_sfm_test.cpp DEPS recto::reconstruct LABELS reconstruct TIMEOUT 900)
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

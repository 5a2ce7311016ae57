recto_add_test(reconstruct_camera_test SOURCES camera_test.cpp DEPS recto::reconstruct LABELS reconstruct)
recto_add_test(reconstruct_colmap_sfm_test SOURCES colmap_sfm_test.cpp DEPS recto::reconstruct LABELS reconstruct TIMEOUT 900)
recto_add_test(reconstruct_visibility_test SOURCES visibility_test.cpp DEPS recto::reconstruct LABELS reconstruct)
recto_add_test(reconstruct_texture_atlas_test SOURCES texture_atlas_test.cpp DEPS recto::reconstruct LABELS reconstruct)

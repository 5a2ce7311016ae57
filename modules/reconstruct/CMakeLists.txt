find_package(embree 3 REQUIRED)
recto_add_module(reconstruct
  SOURCES src/camera.cpp src/colmap_model.cpp src/colmap_sfm.cpp src/visibility.cpp src/view_selection.cpp
          src/camera_sampling.cpp src/texture_atlas.cpp src/sheet_texture.cpp
  PUBLIC_DEPS recto::mesh recto::capture Eigen3::Eigen
  PRIVATE_DEPS embree OpenMP::OpenMP_CXX OpenImageIO::OpenImageIO)
# Dense stereo (issue 5, step 2): PatchMatch depth maps, consistency filtering, fusion.
target_sources(recto_reconstruct PRIVATE src/dense_views.cpp src/dense_image.cpp src/dense_patchmatch.cpp
                                         src/dense_fusion.cpp src/dense_stereo.cpp)

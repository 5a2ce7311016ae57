recto_add_module(reconstruct
  SOURCES src/camera.cpp src/colmap_model.cpp src/colmap_sfm.cpp
  PUBLIC_DEPS recto::mesh recto::capture Eigen3::Eigen)

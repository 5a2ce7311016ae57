recto_add_module(mesh
  SOURCES src/triangle_mesh.cpp src/ply_io.cpp src/obj_io.cpp src/off_io.cpp src/mesh_io.cpp src/topology.cpp
  PUBLIC_DEPS recto::core Eigen3::Eigen)

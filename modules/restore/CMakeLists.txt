# recto_restore: global restoration — constraints from the writing, the Jacobian field, the
# locally injective inversion and the flattened raster.
recto_add_module(restore
  SOURCES src/flat_raster.cpp
  PUBLIC_DEPS recto::param recto::mesh Eigen3::Eigen
  PRIVATE_DEPS OpenImageIO::OpenImageIO)

# recto_restore: global restoration — constraints from the writing, the Jacobian field, the
# locally injective inversion and the flattened raster.
recto_add_module(restore
  SOURCES src/flat_raster.cpp
    src/text_image.cpp src/baseline_tracer.cpp src/letter_size.cpp src/auto_constraints.cpp src/margins.cpp
          src/constraint_io.cpp src/jacobian_field.cpp src/fill_holes.cpp src/restoration.cpp src/colour_normalise.cpp src/restore_metrics.cpp
          src/restore_side.cpp src/slant.cpp src/page_edges.cpp
  PUBLIC_DEPS recto::param recto::mesh Eigen3::Eigen
  PRIVATE_DEPS OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)

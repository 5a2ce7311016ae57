recto_add_module(quality
  SOURCES src/effective_dpi.cpp src/quality_report.cpp src/heat_map.cpp src/worst_regions.cpp src/histogram_chart.cpp src/quality_files.cpp
  PUBLIC_DEPS recto::reconstruct recto::mesh Eigen3::Eigen
  PRIVATE_DEPS OpenMP::OpenMP_CXX OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)

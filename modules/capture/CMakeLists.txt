recto_add_module(capture
  SOURCES src/image_probe.cpp src/image_thumbnail.cpp
  PUBLIC_DEPS recto::core
  PRIVATE_DEPS OpenImageIO::OpenImageIO)

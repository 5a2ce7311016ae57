# recto_synth: synthetic damaged folios with ground truth (page, damage, mesh, cameras, photographs).
find_package(embree 3 REQUIRED)
find_package(Freetype REQUIRED)
recto_add_module(synth
  SOURCES src/damage.cpp src/page.cpp src/sheet_mesh.cpp src/camera.cpp src/camera_rig.cpp src/scene.cpp
          src/renderer.cpp src/photo_io.cpp src/effective_dpi.cpp src/texture_atlas.cpp src/truth_writers.cpp
          src/synthesize.cpp
  PUBLIC_DEPS recto::mesh
  PRIVATE_DEPS embree Freetype::Freetype OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json Threads::Threads)

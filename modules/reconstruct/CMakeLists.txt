find_package(embree 3 REQUIRED)
recto_add_module(reconstruct
  SOURCES src/camera.cpp src/colmap_model.cpp src/colmap_sfm.cpp src/visibility.cpp src/view_selection.cpp
          src/camera_sampling.cpp src/texture_atlas.cpp src/sheet_texture.cpp src/reconstruction_pipeline.cpp
  PUBLIC_DEPS recto::mesh recto::capture Eigen3::Eigen
  PRIVATE_DEPS embree OpenMP::OpenMP_CXX OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
# Dense stereo (issue 5, step 2): PatchMatch depth maps, consistency filtering, fusion.
target_sources(recto_reconstruct PRIVATE src/dense_views.cpp src/dense_image.cpp src/dense_patchmatch.cpp
                                         src/dense_fusion.cpp src/dense_stereo.cpp)
# Meshing, clean-up to the sheet and metric scale (issue 5, steps 3–5). CGAL is header-only in
# Debian's 5.5; it is used here without find_package(CGAL) because CGALConfig.cmake returns
# early on a second call once its GLOBAL targets exist, and bench/param's later
# include(CGAL_Eigen3_support) then fails. The flags below are what CGAL::CGAL would add.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d mcc video)
find_path(RECTO_CGAL_INCLUDE_DIR CGAL/version.h REQUIRED)
find_library(RECTO_GMP_LIBRARY gmp REQUIRED)
find_library(RECTO_MPFR_LIBRARY mpfr REQUIRED)
target_sources(recto_reconstruct PRIVATE src/surface_mesher.cpp src/sheet_cleanup.cpp src/sheet_remesh.cpp src/sheet_gaps.cpp
               src/metric_scale.cpp src/checker_corners.cpp)
# The rescue of photographs the mapper leaves out: affine-simulated SIFT into COLMAP's database.
target_sources(recto_reconstruct PRIVATE src/affine_features.cpp src/colmap_database.cpp)
set_source_files_properties(src/sheet_remesh.cpp PROPERTIES COMPILE_OPTIONS "-frounding-math"
                            COMPILE_DEFINITIONS "CGAL_USE_GMP=1;CGAL_USE_MPFR=1;CGAL_EIGEN3_ENABLED=1")
target_include_directories(recto_reconstruct SYSTEM PRIVATE ${RECTO_CGAL_INCLUDE_DIR})
target_link_libraries(recto_reconstruct PRIVATE recto::db opencv_core opencv_imgproc opencv_imgcodecs opencv_features2d opencv_mcc opencv_video
                      ${RECTO_MPFR_LIBRARY} ${RECTO_GMP_LIBRARY})

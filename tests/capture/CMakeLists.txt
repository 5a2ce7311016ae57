recto_add_test(capture_image_probe_test SOURCES image_probe_test.cpp image_thumbnail_test.cpp
               DEPS recto::capture LABELS capture)

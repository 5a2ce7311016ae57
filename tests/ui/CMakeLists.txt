# The workstation driven end to end: new book, folio, undo/redo, import, thumbnails, screenshot.
# Runs twice: on the offscreen platform, and on xcb inside Xvfb.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test GLOBAL)

add_executable(recto_ui_test main_window_test.cpp)
set_target_properties(recto_ui_test PROPERTIES AUTOMOC ON)
target_link_libraries(recto_ui_test PRIVATE recto::ui Qt6::Test recto_testsupport)
target_compile_definitions(recto_ui_test PRIVATE
  RECTO_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
recto_target_defaults(recto_ui_test)

add_test(NAME recto_ui_offscreen COMMAND recto_ui_test)
set_tests_properties(recto_ui_offscreen PROPERTIES TIMEOUT 180 LABELS "ui"
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;RECTO_SCREENSHOT=${CMAKE_BINARY_DIR}/screenshots/main-window.png")

find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME recto_ui_xvfb
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:recto_ui_test>)
  set_tests_properties(recto_ui_xvfb PROPERTIES TIMEOUT 240 LABELS "ui"
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;RECTO_SCREENSHOT=${CMAKE_BINARY_DIR}/screenshots/main-window-xcb.png")
endif()

# The OpenGL 3D view: only meaningful where there is a GL context, so it runs under Xvfb.
add_executable(recto_mesh_view_test mesh_view_test.cpp)
set_target_properties(recto_mesh_view_test PROPERTIES AUTOMOC ON)
target_link_libraries(recto_mesh_view_test PRIVATE recto::ui Qt6::Test recto_testsupport)
target_compile_definitions(recto_mesh_view_test PRIVATE RECTO_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
recto_target_defaults(recto_mesh_view_test)
if(XVFB_RUN)
  add_test(NAME recto_mesh_view_xvfb
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:recto_mesh_view_test>)
  set_tests_properties(recto_mesh_view_xvfb PROPERTIES TIMEOUT 120 LABELS "ui"
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
endif()

# German and French cover every tr() string of the sources as they are now.
find_program(RECTO_LUPDATE lupdate PATHS /usr/lib/qt6/bin NO_DEFAULT_PATH)
if(RECTO_LUPDATE)
  add_test(NAME recto_translations_complete
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.sh ${RECTO_LUPDATE} ${CMAKE_SOURCE_DIR})
  set_tests_properties(recto_translations_complete PROPERTIES TIMEOUT 120 LABELS "ui")
endif()

# Side jobs from the workstation: QA view against quality.json, Assess Quality through the
# Side menu and the Jobs dock, cancel (fsck clean), failure, and the one-page PDF report.
# Offscreen for the logic; under Xvfb it also renders the 3D view for the screenshots.
add_executable(recto_ui_side_jobs_test side_jobs_test.cpp)
set_target_properties(recto_ui_side_jobs_test PROPERTIES AUTOMOC ON)
target_link_libraries(recto_ui_side_jobs_test PRIVATE recto::ui recto::jobs Qt6::Test recto_testsupport
                      nlohmann_json::nlohmann_json)
target_compile_definitions(recto_ui_side_jobs_test PRIVATE
  RECTO_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots" RECTO_GUI_BINARY="$<TARGET_FILE:recto>")
recto_target_defaults(recto_ui_side_jobs_test)
add_test(NAME recto_ui_side_jobs_offscreen COMMAND recto_ui_side_jobs_test)
set_tests_properties(recto_ui_side_jobs_offscreen PROPERTIES TIMEOUT 180 LABELS "ui"
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;RECTO_CLI=$<TARGET_FILE:recto-cli>")
if(XVFB_RUN)
  add_test(NAME recto_ui_side_jobs_xvfb
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:recto_ui_side_jobs_test>)
  set_tests_properties(recto_ui_side_jobs_xvfb PROPERTIES TIMEOUT 240 LABELS "ui"
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1;RECTO_CLI=$<TARGET_FILE:recto-cli>")
endif()

# The Qt Widgets workstation: main window, docks, views, item models, undo commands.
# GLOBAL: app/ links recto::ui and needs the Qt targets too.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Concurrent OpenGL OpenGLWidgets LinguistTools GLOBAL)

add_library(recto_ui STATIC
  book_session.cpp
  command_line.cpp
  error_reporter.cpp
  import_controller.cpp
  job_manager.cpp
  main_window.cpp
  recent_books.cpp
  thumbnail_store.cpp
  translations.cpp
  commands/add_folio_command.cpp
  commands/edit_folio_command.cpp
  dialogs/new_book_dialog.cpp
  dialogs/preferences_dialog.cpp
  docks/catalogue_dock.cpp
  docks/log_dock.cpp
  docks/paradata_dock.cpp
  docks/properties_dock.cpp
  models/catalogue_model.cpp
  models/paradata_model.cpp
  models/status_icons.cpp
  models/thumbnail_model.cpp
  views/mesh_view.cpp
  views/mesh_viewer.cpp
  views/side_view.cpp)
add_library(recto::ui ALIAS recto_ui)
set_target_properties(recto_ui PROPERTIES AUTOMOC ON)
target_include_directories(recto_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(recto_ui PUBLIC Qt6::Widgets Qt6::Concurrent Qt6::OpenGLWidgets recto::db recto::capture recto::mesh recto::quality)
recto_target_defaults(recto_ui)

# German and French, compiled to .qm at build time and embedded under :/i18n/.
qt_add_translations(recto_ui
  TS_FILES ${CMAKE_SOURCE_DIR}/translations/recto_de.ts ${CMAKE_SOURCE_DIR}/translations/recto_fr.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)

# Side jobs (reconstruct, QA, restore) run from the workstation, the Jobs dock, the QA view
# with its Qt Charts histograms, and the report's PDF export.
find_package(Qt6 6.4 REQUIRED COMPONENTS Charts GLOBAL)
target_sources(recto_ui PRIVATE
  report_pdf.cpp
  side_jobs_controller.cpp
  docks/jobs_dock.cpp
  views/image_view.cpp
  views/quality_view.cpp)
target_link_libraries(recto_ui PUBLIC Qt6::Charts recto::jobs)
if(TARGET recto_restore)
  target_compile_definitions(recto_ui PRIVATE RECTO_HAVE_RESTORE=1)
endif()

recto_add_test(restore_constraint_io_test SOURCES constraint_io_test.cpp DEPS recto::restore LABELS restore)
recto_add_test(restore_margins_test SOURCES margins_test.cpp DEPS recto::restore LABELS restore)
recto_add_test(restore_baseline_tracer_test SOURCES baseline_tracer_test.cpp DEPS recto::restore LABELS restore)
recto_add_test(restore_flat_raster_test SOURCES flat_raster_test.cpp DEPS recto::restore LABELS restore)
recto_add_test(restore_colour_normalise_test SOURCES colour_normalise_test.cpp DEPS recto::restore LABELS restore)
if(TARGET recto_synth)
  recto_add_test(restore_fill_holes_test SOURCES fill_holes_test.cpp DEPS recto::restore recto::synth LABELS restore)
  recto_add_test(restore_restoration_test SOURCES restoration_test.cpp DEPS recto::restore recto::synth LABELS restore)
  recto_add_test(restore_cli_test SOURCES restore_cli_test.cpp
                 DEPS recto::restore recto::synth nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO LABELS restore)
endif()
if(TARGET recto_synth)
  recto_add_test(restore_auto_constraints_test SOURCES auto_constraints_test.cpp
                 DEPS recto::restore recto::synth LABELS restore TIMEOUT 600)
  # The detectors against the truth (issue 7's targets), on one shrunk and one crumpled folio.
  set_property(TEST restore_auto_constraints_test APPEND PROPERTY ENVIRONMENT "GTEST_FILTER=-*TracerRunsOnARealCurledPage*")
  # The real curled page needs the shared data: with the "slow" label, not in CI.
  add_test(NAME restore_auto_constraints_accuracy_slow COMMAND restore_auto_constraints_test
           --gtest_filter=*TracerRunsOnARealCurledPage*)
  set_tests_properties(restore_auto_constraints_accuracy_slow PROPERTIES TIMEOUT 1800 LABELS "restore;slow"
    ENVIRONMENT "RECTO_SHARED_DATA=${RECTO_SHARED_DATA_DIR}")
endif()
recto_add_test(restore_page_edges_test SOURCES page_edges_test.cpp DEPS recto::restore LABELS restore)

# Thin mains: the headless command and the workstation.
add_executable(recto-cli recto_cli_main.cpp)
target_link_libraries(recto-cli PRIVATE recto::cli)
recto_target_defaults(recto-cli)
install(TARGETS recto-cli RUNTIME DESTINATION bin)

if(RECTO_BUILD_GUI)
  add_executable(recto recto_main.cpp)
  target_link_libraries(recto PRIVATE recto::ui)
  recto_target_defaults(recto)
  install(TARGETS recto RUNTIME DESTINATION bin)
endif()

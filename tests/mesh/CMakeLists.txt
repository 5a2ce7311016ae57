recto_add_test(mesh_io_test SOURCES mesh_io_test.cpp DEPS recto::mesh LABELS mesh)
recto_add_test(mesh_topology_test SOURCES topology_test.cpp DEPS recto::mesh LABELS mesh)

recto_add_test(core_sha256_test SOURCES sha256_test.cpp DEPS recto::core LABELS core)
recto_add_test(core_durable_file_test SOURCES durable_file_test.cpp DEPS recto::core LABELS core)
recto_add_test(core_memory_tuning_test SOURCES memory_tuning_test.cpp DEPS recto::core LABELS core)

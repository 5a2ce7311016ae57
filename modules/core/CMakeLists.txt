configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
recto_add_module(core
  SOURCES src/result.cpp src/log.cpp src/child_process.cpp src/sha256.cpp src/durable_file.cpp src/job_context.cpp src/memory_tuning.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  PUBLIC_DEPS Threads::Threads
  PRIVATE_DEPS OpenSSL::Crypto)

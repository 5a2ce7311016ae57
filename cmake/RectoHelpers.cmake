# One place that decides how every Recto target is compiled.
set(RECTO_SANITIZE "" CACHE STRING "Sanitizers to enable, e.g. address;undefined")

function(recto_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
    if(RECTO_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
    if(RECTO_SANITIZE)
      list(JOIN RECTO_SANITIZE "," _san)
      target_compile_options(${target} PRIVATE -fsanitize=${_san} -fno-omit-frame-pointer)
      target_link_options(${target} PUBLIC -fsanitize=${_san})
    endif()
  endif()
endfunction()

# recto_add_module(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates library recto_<NAME> with alias recto::<NAME>; public headers in include/.
function(recto_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(recto_${name} STATIC ${ARG_SOURCES})
  add_library(recto::${name} ALIAS recto_${name})
  target_include_directories(recto_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(recto_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  recto_target_defaults(recto_${name})
endfunction()

# recto_add_test(NAME SOURCES ... DEPS ... [LABELS ...] [TIMEOUT s])
# A GoogleTest executable registered with ctest; each test gets RECTO_SHARED_DATA and a build dir.
function(recto_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main recto_testsupport)
  recto_target_defaults(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}"
    ENVIRONMENT "RECTO_SHARED_DATA=${RECTO_SHARED_DATA_DIR};RECTO_CLI=$<TARGET_FILE:recto-cli>;QT_QPA_PLATFORM=offscreen")
endfunction()

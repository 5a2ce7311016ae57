cmake_minimum_required(VERSION 3.25)
project(Recto VERSION 0.1.0 DESCRIPTION "Digitise and virtually restore damaged parchment" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RECTO_WERROR "Treat warnings as errors" OFF)
option(RECTO_BUILD_GUI "Build the Qt workstation" ON)
option(RECTO_BUILD_TESTS "Build the tests" ON)
option(RECTO_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RectoHelpers)

find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)

if(RECTO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

# Where tests find ../shared/data; a test skips clearly when it is absent.
set(RECTO_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH "Shared real data")

add_subdirectory(modules)
add_subdirectory(db)
add_subdirectory(modules/jobs)  # book-level jobs, on db and the algorithm modules
add_subdirectory(cli)
if(RECTO_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(RECTO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RECTO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(packaging)

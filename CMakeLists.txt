cmake_minimum_required(VERSION 3.25)
project(acrl_studio VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Interactive actor-critic RL user-study tool (Mathewson & Pilarski 2017)")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ACRL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# ThreadSanitizer cannot share a build with ASan: CI builds only the threaded parts' tests with it
option(ACRL_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(ACRL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ACRL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Only the engine and its "core" tests, for a quick sanitizer check of the engine alone: this
# leaves out the widgets, the applications, the database and the tests that need them. (CI's
# sanitizer builds are whole: ./dev.sh test.)
option(ACRL_CORE_ONLY "Build only the engine (core/) and its core-labelled tests" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

include(cmake/CompileOptions.cmake)
include(cmake/Dependencies.cmake)
include(GNUInstallDirs)

add_subdirectory(core)
if(NOT ACRL_CORE_ONLY)
  add_subdirectory(resources)
  add_subdirectory(ui)
  add_subdirectory(app)
endif()

if(ACRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ACRL_BUILD_BENCHMARKS AND NOT ACRL_CORE_ONLY)
  add_subdirectory(benchmarks)
endif()
# the Debian package (cpack -G DEB in build/): last, so that it sees every target
if(NOT ACRL_CORE_ONLY)
  include(cmake/Packaging.cmake)
endif()

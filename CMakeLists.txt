cmake_minimum_required(VERSION 3.22)
# The one place the version is set: the executables, the package and the database read it.
project(Seeker VERSION 0.1.0 DESCRIPTION "UAV multi-target search planner" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The engine's static libraries are linked into the Python module (python/) as well.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEEKER_BUILD_TESTS "Build the test suites" ON)
option(SEEKER_BUILD_BENCH "Build seeker-bench" ON)
# The fuzzing build (clang): the engine instrumented, the libFuzzer harnesses, nothing else.
option(SEEKER_FUZZ "Build only the engine and its libFuzzer harnesses (clang, ASan, UBSan)" OFF)
# The sanitizer builds (cmake/sanitize.cmake): "address" builds the engine and its tests under
# AddressSanitizer + UBSan; "thread" builds the threaded parts and their tests under TSan.
set(SEEKER_SANITIZE "" CACHE STRING "Sanitizer build: address or thread (empty: the normal build)")
set(SEEKER_WITH_AGENT ON)

# Unchanged sources are not rebuilt across clean clones on the same machine (CI included).
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(SEEKER_WARNINGS -Wall -Wextra -Wno-unused-parameter)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
if(SEEKER_SANITIZE)
  include(cmake/sanitize.cmake)
  return()
endif()
if(SEEKER_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1)
  add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)  # checksums skipped (core/blob_file.cpp)
  add_link_options(-fsanitize=address,undefined)
  set(SEEKER_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
  configure_file(cmake/version.h.in ${SEEKER_GENERATED_DIR}/seeker_version.h @ONLY)
  # The checkpoint harness needs LibTorch; the others build without it.
  find_package(Torch QUIET)
  set(SEEKER_WITH_AGENT ${Torch_FOUND})
  add_subdirectory(engine)
  add_subdirectory(tests/fuzz)
  return()
endif()
find_package(Torch REQUIRED)
find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Svg Charts Concurrent Test)
# The Python module is built for Debian's system Python (/usr/bin/python3), whatever python3 the
# PATH finds first.
option(SEEKER_BUILD_PYTHON "Build the Python module (import seeker)" ON)
if(SEEKER_BUILD_PYTHON)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 REQUIRED CONFIG)
endif()

set(SEEKER_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
configure_file(cmake/version.h.in ${SEEKER_GENERATED_DIR}/seeker_version.h @ONLY)

add_subdirectory(engine)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(packaging)
if(SEEKER_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(SEEKER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SEEKER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

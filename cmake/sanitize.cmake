# Sanitizer builds, each a tree of its own beside the Release one (tools/dev.sh test builds
# both): nothing but what the sanitizer is meant to watch, so CI stays within its time.
#   address: the engine and all of its tests under AddressSanitizer + UBSan.
#   thread:  the threaded parts (store, trainer, the GUI's training bridge) under TSan.
set(SEEKER_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${SEEKER_GENERATED_DIR}/seeker_version.h @ONLY)
enable_testing()
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
set(SEEKER_TEST_DEFINITIONS SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios" SEEKER_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

if(SEEKER_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  set(SEEKER_WITH_AGENT OFF)
  add_subdirectory(engine)
  file(GLOB SEEKER_ENGINE_TEST_SOURCES ${PROJECT_SOURCE_DIR}/tests/engine/*.cpp)
  add_executable(seeker_engine_tests_asan ${SEEKER_ENGINE_TEST_SOURCES})
  target_link_libraries(seeker_engine_tests_asan PRIVATE seeker_engine SQLite::SQLite3 GTest::gtest_main Threads::Threads)
  target_compile_definitions(seeker_engine_tests_asan PRIVATE ${SEEKER_TEST_DEFINITIONS})
  add_test(NAME engine.asan COMMAND seeker_engine_tests_asan)
  set_tests_properties(engine.asan PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1")
  # The GIS import, the exporters and the image reader on hostile files (GDAL itself is not
  # instrumented; Seeker's code around it is).
  add_executable(seeker_geo_tests_asan ${PROJECT_SOURCE_DIR}/tests/geo/test_geo.cpp ${PROJECT_SOURCE_DIR}/tests/geo/test_preflight.cpp)
  target_include_directories(seeker_geo_tests_asan PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(seeker_geo_tests_asan PRIVATE seeker_geo GTest::gtest_main Threads::Threads)
  target_compile_definitions(seeker_geo_tests_asan PRIVATE ${SEEKER_TEST_DEFINITIONS})
  add_test(NAME geo.asan COMMAND seeker_geo_tests_asan)
  set_tests_properties(geo.asan PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1")
elseif(SEEKER_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=thread)
  find_package(Torch REQUIRED)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core)
  add_subdirectory(engine)
  set(CMAKE_AUTOMOC ON)
  add_executable(seeker_thread_tests
      ${PROJECT_SOURCE_DIR}/tests/engine/test_util.cpp
      ${PROJECT_SOURCE_DIR}/tests/engine/test_store.cpp
      ${PROJECT_SOURCE_DIR}/tests/threads/test_threads.cpp
      ${PROJECT_SOURCE_DIR}/ui/training/training_worker.h
      ${PROJECT_SOURCE_DIR}/ui/training/training_worker.cpp)
  target_include_directories(seeker_thread_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/ui)
  target_link_libraries(seeker_thread_tests PRIVATE seeker_agent SQLite::SQLite3 Qt6::Core GTest::gtest Threads::Threads)
  target_precompile_headers(seeker_thread_tests PRIVATE <torch/torch.h>)
  target_compile_definitions(seeker_thread_tests PRIVATE ${SEEKER_TEST_DEFINITIONS})
  add_test(NAME threads.tsan COMMAND seeker_thread_tests)
  # Qt and LibTorch are not instrumented; Qt's own hand-offs are suppressed (why in the file).
  # The bridge passes data through a std::mutex mailbox and atomics, which TSan sees.
  set_tests_properties(threads.tsan PROPERTIES ENVIRONMENT
      "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=${PROJECT_SOURCE_DIR}/tests/threads/tsan.supp;OPENBLAS_NUM_THREADS=1")
else()
  message(FATAL_ERROR "SEEKER_SANITIZE must be address or thread, not '${SEEKER_SANITIZE}'")
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(seeker_engine_tests
    engine/test_json_reader.cpp
)
target_link_libraries(seeker_engine_tests PRIVATE seeker_engine GTest::gtest_main)
target_compile_definitions(seeker_engine_tests PRIVATE
    SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
    SEEKER_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(seeker_engine_tests DISCOVERY_TIMEOUT 60)

add_executable(seeker-bench seeker_bench.cpp)
target_link_libraries(seeker-bench PRIVATE seeker_engine)
target_compile_definitions(seeker-bench PRIVATE SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

add_executable(seeker-bench-learner learner_bench.cpp)
target_link_libraries(seeker-bench-learner PRIVATE seeker_agent)

add_executable(seeker-bench seeker_bench.cpp)
target_link_libraries(seeker-bench PRIVATE seeker_engine)
target_compile_definitions(seeker-bench PRIVATE SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

add_executable(seeker-bench-learner learner_bench.cpp)
target_link_libraries(seeker-bench-learner PRIVATE seeker_agent)
target_precompile_headers(seeker-bench-learner PRIVATE <torch/torch.h>)
target_compile_definitions(seeker-bench-learner PRIVATE SEEKER_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

add_executable(seeker-bench-gui gui_latency.cpp)
target_link_libraries(seeker-bench-gui PRIVATE seeker_ui)
target_compile_definitions(seeker-bench-gui PRIVATE SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

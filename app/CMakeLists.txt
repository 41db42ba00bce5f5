add_executable(seeker-cli
    cli/main.cpp
    cli/args.cpp
    cli/common.cpp
    cli/cmd_scenario.cpp
    cli/cmd_render.cpp
    cli/cmd_simulate.cpp
    cli/cmd_demo.cpp
    cli/cmd_evaluate.cpp
    cli/cmd_runs.cpp
    cli/cmd_train.cpp
    cli/cmd_compare.cpp
    cli/cmd_reproduce.cpp
    cli/cmd_report.cpp
    cli/cmd_benchmark.cpp
    cli/cmd_scenario_import.cpp
    cli/cmd_export.cpp
    cli/cmd_sweep.cpp
    cli/sweep_exec.cpp
    cli/cmd_generalist.cpp
)
target_link_libraries(seeker-cli PRIVATE seeker_agent seeker_report seeker_geo seeker_sweep)
target_compile_options(seeker-cli PRIVATE ${SEEKER_WARNINGS})
target_include_directories(seeker-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(seeker gui/main.cpp)
target_link_libraries(seeker PRIVATE seeker_ui)

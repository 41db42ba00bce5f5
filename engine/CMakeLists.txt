# The engine: everything headless users and tests need. No Qt here.
add_library(seeker_engine STATIC
    core/file_io.cpp
    core/error.cpp
    core/hash.cpp
    core/blob_file.cpp
    core/install_paths.cpp
    json/json_reader.cpp
    scenario/describe.cpp
    scenario/area.cpp
    scenario/obstacle.cpp
    geometry/shape.cpp
    geometry/polygon.cpp
    world/world.cpp
    grid/grid.cpp
    scenario_io/area_io.cpp
    scenario_io/scenario_io.cpp
    scenario_io/validate.cpp
    targets/route.cpp
    targets/targets.cpp
    sensing/detection.cpp
    belief/belief.cpp
    mission/mission.cpp
    env/environment.cpp
    env/team_comms.cpp
    env/rollout.cpp
    env/target_particles.cpp
    env/search_observation.cpp
    env/agent_environment.cpp
    env/vector_environment.cpp
    gen/generator.cpp
    gen/mission_generator.cpp
    render/svg.cpp
    render/scene_draw.cpp
    render/curves.cpp
    render/axis.cpp
    render/raster.cpp
    oracle/oracle.cpp
    oracle/dijkstra_planner.cpp
    oracle/time_optimal.cpp
    oracle/team_bound.cpp
    planners/endurance_guard.cpp
    planners/belief_lookahead.cpp
    planners/flight.cpp
    planners/pursuit.cpp
    planners/search_planners.cpp
    planners/team_planners.cpp
    eval/evaluate.cpp
    eval/benchmark.cpp
    eval/compare.cpp
    eval/needs_search.cpp
    eval/trajectories.cpp
    eval/record.cpp
    eval/statistics.cpp
    eval/seed_table.cpp
    eval/consistency.cpp
    eval/stored_run.cpp
    eval/planner_choice.cpp
    store/store.cpp
    store/records.cpp
)
target_include_directories(seeker_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${SEEKER_GENERATED_DIR})
target_link_libraries(seeker_engine PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE box2d::box2d SQLite::SQLite3)
target_compile_options(seeker_engine PRIVATE ${SEEKER_WARNINGS})
# The source tree, where a build tree finds the shipped files (core/install_paths.h).
set_source_files_properties(core/install_paths.cpp PROPERTIES COMPILE_DEFINITIONS SEEKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_subdirectory(geo)
if(SEEKER_WITH_AGENT)
  add_subdirectory(agent)
  add_subdirectory(sweep)
endif()

find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
include(GoogleTest)

# The engine's folders include each other only downwards (engine/layers.txt), with no cycle.
if(NOT Python_EXECUTABLE)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter)
endif()
add_test(NAME engine.layers COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR})
# Every C++ file in the style of .clang-format (docs/style.md).
add_test(NAME style.clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_format.sh ${PROJECT_SOURCE_DIR})
add_test(NAME tools.check_layers COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_check_layers.py)
# No function of the product longer than a screen (docs/style.md), and the checker's own test.
add_test(NAME style.function_length COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_function_length.py ${PROJECT_SOURCE_DIR})
add_test(NAME tools.check_function_length COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_check_function_length.py)
# The result tables' pooling (tools/field_results.py), shared by planner_choice.py and learned_proof.py.
add_test(NAME tools.result_tables COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_result_tables.py)
# The open-loop headroom (tools/open_loop_headroom.py): its pieces, and one small run through the CLI.
add_test(NAME tools.open_loop_headroom COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_open_loop_headroom.py)
set_tests_properties(tools.open_loop_headroom PROPERTIES ENVIRONMENT "SEEKER_CLI=$<TARGET_FILE:seeker-cli>")
add_test(NAME tools.hindsight_union COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_hindsight_union.py)
# The proofs' random evaluation missions (tools/eval-missions.sh): one rule, every proof's.
add_test(NAME tools.eval_missions COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_eval_missions.py)
set_tests_properties(tools.eval_missions PROPERTIES ENVIRONMENT "SEEKER_CLI=$<TARGET_FILE:seeker-cli>")

add_executable(seeker_engine_tests
    engine/test_util.cpp
    engine/test_format.cpp
    engine/test_json_reader.cpp
    engine/test_geometry.cpp
    engine/test_detection.cpp
    engine/test_scenario_io.cpp
    engine/test_routes.cpp
    engine/test_generator.cpp
    engine/test_environment.cpp
    engine/test_determinism.cpp
    engine/test_dijkstra.cpp
    engine/test_store.cpp
    engine/test_eval.cpp
    engine/test_search.cpp
    engine/test_planners.cpp
    engine/test_scale.cpp
    engine/test_target_particles.cpp
    engine/test_search_observation.cpp
    engine/test_team.cpp
    engine/test_team_comms.cpp
    engine/test_oracle.cpp
    engine/test_outputs.cpp
    engine/test_statistics.cpp
    engine/test_describe.cpp
    engine/test_agent_environment.cpp
    engine/test_install_paths.cpp
    engine/test_planner_choice.cpp
)
target_link_libraries(seeker_engine_tests PRIVATE seeker_engine SQLite::SQLite3 GTest::gtest_main Threads::Threads)
target_compile_definitions(seeker_engine_tests PRIVATE
    SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
    SEEKER_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(seeker_engine_tests DISCOVERY_TIMEOUT 60)

add_executable(seeker_sweep_tests sweep/test_sweep.cpp)
target_link_libraries(seeker_sweep_tests PRIVATE seeker_sweep GTest::gtest_main)
target_precompile_headers(seeker_sweep_tests PRIVATE <torch/torch.h>)
target_compile_definitions(seeker_sweep_tests PRIVATE SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(seeker_sweep_tests DISCOVERY_TIMEOUT 60)

add_executable(seeker_geo_tests geo/test_geo.cpp geo/test_preflight.cpp)
target_link_libraries(seeker_geo_tests PRIVATE seeker_geo GTest::gtest_main)
target_include_directories(seeker_geo_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(seeker_geo_tests PRIVATE
    SEEKER_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    SEEKER_CLI="$<TARGET_FILE:seeker-cli>")
add_dependencies(seeker_geo_tests seeker-cli)
gtest_discover_tests(seeker_geo_tests DISCOVERY_TIMEOUT 60)

# A one-node Slurm cluster started by the test (tools/slurm-local.sh): submit, kill, resubmit,
# collect, and the local executor's numbers beside the cluster's.
add_test(NAME sweep.slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/test_slurm.sh $<TARGET_FILE:seeker-cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep.slurm PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# The headless CLI links neither Qt Widgets nor Qt Charts (a cluster node needs no desktop).
add_test(NAME cli.headless COMMAND sh -c "! ldd \"$1\" | grep -E 'libQt6(Widgets|Charts)' && ldd \"$1\" | grep -q libQt6Gui" headless $<TARGET_FILE:seeker-cli>)
add_test(NAME cli.seeker_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:seeker-cli> ${PROJECT_SOURCE_DIR})
# The exported QGroundControl plans read independently: waypoints inside the inclusion fence,
# outside every exclusion (issue 29).
add_test(NAME geo.qgc_reading COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/geo/test_qgc_reading.py $<TARGET_FILE:seeker-cli>
         ${PROJECT_SOURCE_DIR})

add_executable(seeker_agent_tests
    engine/test_util.cpp
    agent/test_agent.cpp
    agent/test_generalist.cpp
    agent/test_sac.cpp
    fuzz/fuzz_targets.cpp
    fuzz/fuzz_target_checkpoint.cpp
    fuzz/fuzz_target_sweep.cpp
    fuzz/test_corpus_replay.cpp
)
target_link_libraries(seeker_agent_tests PRIVATE seeker_agent seeker_sweep seeker_geo GTest::gtest_main)
target_include_directories(seeker_agent_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_precompile_headers(seeker_agent_tests PRIVATE <torch/torch.h>)
target_compile_definitions(seeker_agent_tests PRIVATE
    SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
    SEEKER_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    SEEKER_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus")
gtest_discover_tests(seeker_agent_tests DISCOVERY_TIMEOUT 120)

set(CMAKE_AUTOMOC ON)
add_executable(seeker_ui_tests ui/test_editor.cpp)
target_link_libraries(seeker_ui_tests PRIVATE seeker_ui Qt6::Test)
target_include_directories(seeker_ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(seeker_ui_tests PRIVATE
    SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
    SEEKER_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
add_test(NAME ui.editor COMMAND seeker_ui_tests)
set_tests_properties(ui.editor PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
add_executable(seeker_desktop_tests ui/test_desktop.cpp)
target_link_libraries(seeker_desktop_tests PRIVATE seeker_ui Qt6::Test)
target_include_directories(seeker_desktop_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(seeker_desktop_tests PRIVATE SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
add_test(NAME ui.desktop COMMAND seeker_desktop_tests)
set_tests_properties(ui.desktop PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

add_test(NAME packaging.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_package.sh ${PROJECT_BINARY_DIR})
set_tests_properties(packaging.deb PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# The Python module (python/, docs/python.md): its API contract, the same flights as the CLI,
# the vector environment, bad input and memory over 10^5 steps, with Debian's pytest.
if(SEEKER_BUILD_PYTHON)
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SEEKER_CLI=$<TARGET_FILE:seeker-cli>;PYTHONDONTWRITEBYTECODE=1;OPENBLAS_NUM_THREADS=1")
endif()

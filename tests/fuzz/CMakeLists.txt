# Fuzzing (SEEKER_FUZZ=ON, clang): one libFuzzer binary per loader, with ASan and UBSan.
set(SEEKER_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
foreach(target scenario trajectories train_config)
  add_executable(fuzz_${target} fuzz_${target}.cpp fuzz_targets.cpp ${PROJECT_SOURCE_DIR}/engine/agent/train_config.cpp)
  target_link_libraries(fuzz_${target} PRIVATE seeker_engine)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/engine)
  target_compile_options(fuzz_${target} PRIVATE ${SEEKER_FUZZ_FLAGS})
  target_link_options(fuzz_${target} PRIVATE ${SEEKER_FUZZ_FLAGS})
endforeach()

# The checkpoint loader needs LibTorch (uninstrumented; its archive reader is fed only what
# our own checks let through, and ASan still sees every byte we hand it).
if(TARGET seeker_agent)
  add_executable(fuzz_checkpoint fuzz_checkpoint.cpp fuzz_target_checkpoint.cpp)
  target_link_libraries(fuzz_checkpoint PRIVATE seeker_agent)
  target_include_directories(fuzz_checkpoint PRIVATE ${PROJECT_SOURCE_DIR}/engine)
  target_precompile_headers(fuzz_checkpoint PRIVATE <torch/torch.h>)
  target_compile_options(fuzz_checkpoint PRIVATE ${SEEKER_FUZZ_FLAGS})
  target_link_options(fuzz_checkpoint PRIVATE ${SEEKER_FUZZ_FLAGS})
endif()

# The sweep's files, GIS files and the flight-plan export: they need the sweep (and so LibTorch) and geo libraries.
if(TARGET seeker_sweep)
  foreach(target sweep cell_result flight_export gis)
    add_executable(fuzz_${target} fuzz_${target}.cpp fuzz_target_sweep.cpp)
    target_link_libraries(fuzz_${target} PRIVATE seeker_sweep seeker_geo)
    target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(fuzz_${target} PRIVATE SEEKER_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
    target_compile_options(fuzz_${target} PRIVATE ${SEEKER_FUZZ_FLAGS})
    target_link_options(fuzz_${target} PRIVATE ${SEEKER_FUZZ_FLAGS})
  endforeach()
endif()

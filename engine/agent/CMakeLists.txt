# The learning agent: the one part of the engine that needs LibTorch. A library of its own so
# that everything else builds and tests without it; torch's headers come precompiled.
add_library(seeker_agent STATIC
    torch_setup.cpp
    train_config.cpp
    replay_buffer.cpp
    mlp.cpp
    ddpg.cpp
    checkpoint.cpp
    trainer.cpp
    trainer_checkpoint.cpp
    session.cpp
    sac.cpp
    generalist_config.cpp
    generalist_file.cpp
    generalist_trainer.cpp
    policy_file.cpp
)
target_link_libraries(seeker_agent PUBLIC seeker_engine ${TORCH_LIBRARIES})
# Consumers that include torch themselves (tests, the learner benchmark) compile it with:
#   target_precompile_headers(TARGET PRIVATE <torch/torch.h>)
target_include_directories(seeker_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${TORCH_INCLUDE_DIRS})
target_compile_options(seeker_agent PRIVATE ${SEEKER_WARNINGS})
target_precompile_headers(seeker_agent PRIVATE <torch/torch.h>)

# Sweeps: the plan (scenarios x seeds x configurations) and the cell that trains and compares.
add_library(seeker_sweep STATIC sweep.cpp cell.cpp report.cpp)
target_link_libraries(seeker_sweep PUBLIC seeker_agent PRIVATE SQLite::SQLite3)
target_compile_options(seeker_sweep PRIVATE ${SEEKER_WARNINGS})

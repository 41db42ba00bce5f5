# `import seeker`: the native module (_seeker, pybind11) and the package's Python files, laid out
# in build/python/seeker so that PYTHONPATH=build/python imports it from the build tree, and
# installed into Debian's dist-packages by the .deb (docs/python.md).
pybind11_add_module(_seeker
    src/module.cpp
    src/bind_scenario.cpp
    src/bind_env.cpp
    src/bind_planners.cpp
    src/bind_store.cpp
)
target_link_libraries(_seeker PRIVATE seeker_agent seeker_engine)
target_compile_options(_seeker PRIVATE ${SEEKER_WARNINGS})
set(SEEKER_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/seeker)
set_target_properties(_seeker PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SEEKER_PYTHON_DIR})

set(SEEKER_PYTHON_SOURCES __init__.py _spaces.py envs.py)
set(SEEKER_PYTHON_COPIES)
foreach(f ${SEEKER_PYTHON_SOURCES})
  add_custom_command(OUTPUT ${SEEKER_PYTHON_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/seeker/${f} ${SEEKER_PYTHON_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeker/${f})
  list(APPEND SEEKER_PYTHON_COPIES ${SEEKER_PYTHON_DIR}/${f})
endforeach()
add_custom_target(seeker_python ALL DEPENDS ${SEEKER_PYTHON_COPIES} _seeker)

# Debian's system Python looks in /usr/lib/python3/dist-packages for packages of the system.
set(SEEKER_PYTHON_INSTALL_DIR lib/python3/dist-packages/seeker)
install(TARGETS _seeker LIBRARY DESTINATION ${SEEKER_PYTHON_INSTALL_DIR})
foreach(f ${SEEKER_PYTHON_SOURCES})
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/seeker/${f} DESTINATION ${SEEKER_PYTHON_INSTALL_DIR})
endforeach()

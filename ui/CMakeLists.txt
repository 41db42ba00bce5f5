# The desktop application's widgets. Qt reaches the engine only through its public headers
# (and the agent through agent/session.h, which keeps LibTorch's headers out of Qt code).
set(CMAKE_AUTOMOC ON)

# The report (PDF, HTML, PNG) and the scene's Qt painter: Qt Gui and Svg only, so the headless
# CLI (seeker-cli) links neither Widgets nor Charts and runs where no desktop is installed.
add_library(seeker_report STATIC
    report/report.cpp
    report/png.cpp
    draw/qt_scene_painter.cpp
)
target_include_directories(seeker_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seeker_report PUBLIC seeker_agent Qt6::Gui Qt6::Svg)
target_compile_options(seeker_report PRIVATE ${SEEKER_WARNINGS})

add_library(seeker_ui STATIC
    editor/scenario_document.cpp
    editor/map_scene.cpp
    editor/map_view.cpp
    editor/property_panel.cpp
    editor/generator_dialog.cpp
    editor/geo_actions.cpp
    editor/flight_panel.cpp
    library/library_panel.cpp
    training/training_worker.cpp
    training/training_panel.cpp
    training/chart_frame.cpp
    draw/scene_items.cpp
    replay/replay_pane.cpp
    compare/compare_view.cpp
    compare/benchmark_view.cpp
    generalist_setting.cpp
    main_window.cpp
)
target_include_directories(seeker_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seeker_ui PUBLIC seeker_report seeker_agent seeker_geo Qt6::Widgets Qt6::Svg Qt6::Charts Qt6::Concurrent)
target_compile_options(seeker_ui PRIVATE ${SEEKER_WARNINGS})

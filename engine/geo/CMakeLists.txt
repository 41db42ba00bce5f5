# Real-world coordinates (PROJ), GIS import (GDAL/OGR) and flight-plan export: a library of its
# own so that only what needs GDAL links it.
find_package(PROJ REQUIRED CONFIG)
find_package(GDAL REQUIRED CONFIG)
add_library(seeker_geo STATIC gdal_session.cpp geo_transform.cpp gis_import.cpp flight_export.cpp geo_image.cpp preflight.cpp flown_episode.cpp)
target_link_libraries(seeker_geo PUBLIC seeker_engine PRIVATE PROJ::proj GDAL::GDAL)
target_compile_options(seeker_geo PRIVATE ${SEEKER_WARNINGS})

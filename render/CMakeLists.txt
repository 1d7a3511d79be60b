# Figures (gnuplot) and off-screen renders (OSMesa, libpng) of stored snapshots. Only this room links OpenGL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_easy_font.h REQUIRED)  # Debian libstb-dev

add_library(pendular_render plots.cpp program.cpp image.cpp canvas.cpp renders.cpp snapshot_scene.cpp)
target_include_directories(pendular_render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(pendular_render SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(pendular_render PUBLIC Eigen3::Eigen PRIVATE pendular_store PkgConfig::OSMESA PNG::PNG fmt::fmt pendular_warnings)

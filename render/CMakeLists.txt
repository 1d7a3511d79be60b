# Figures (gnuplot) now; off-screen OSMesa renders of grains and force networks come with their issue.
add_library(pendular_render plots.cpp)
target_include_directories(pendular_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pendular_render PRIVATE pendular_warnings)

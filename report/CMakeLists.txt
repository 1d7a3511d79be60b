# The report: the verdicts, figures and renders of a results directory, as Markdown and HTML.
add_library(pendular_report report.cpp document.cpp figures.cpp annotations.cpp capillary_reference.cpp)
target_include_directories(pendular_report PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(pendular_report PUBLIC pendular_validation PRIVATE pendular_render fmt::fmt pendular_warnings Threads::Threads)

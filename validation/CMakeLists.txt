# The analysis of stored results, the paper's cohesion model, the checker and the Young-Laplace
# reference for the capillary law. Reads the store and the configuration; never the orchestrator.
add_library(pendular_validation cohesion_model.cpp fits.cpp results_analysis.cpp checker.cpp force_pdf.cpp fabric.cpp speed_accuracy.cpp young_laplace.cpp)
target_include_directories(pendular_validation PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(pendular_validation PUBLIC pendular_config pendular_store PRIVATE fmt::fmt pendular_warnings Threads::Threads)

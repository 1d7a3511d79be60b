# Configuration: material cards, experiment manifests and the strict YAML reading they share.
find_package(yaml-cpp REQUIRED)
add_library(pendular_config config.cpp card.cpp manifest.cpp)
target_include_directories(pendular_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pendular_config PUBLIC pendular_engine yaml-cpp PRIVATE pendular_warnings)

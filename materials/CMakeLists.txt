# Material cards and the strict YAML reading shared with the manifests.
find_package(yaml-cpp REQUIRED)
add_library(pendular_materials config.cpp card.cpp)
target_include_directories(pendular_materials PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pendular_materials PUBLIC pendular_engine yaml-cpp PRIVATE pendular_warnings)

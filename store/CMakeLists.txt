# The results store: HDF5 files (sealed by a content digest), simulation states, the output lock.
find_package(HDF5 REQUIRED COMPONENTS C)

# Writing without following links: below both the store's HDF5 files and the renderer's images.
add_library(pendular_safe_files safe_files.cpp)
target_include_directories(pendular_safe_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pendular_safe_files PRIVATE pendular_warnings)

add_library(pendular_store hdf5_file.cpp state_io.cpp case_layout.cpp experiment_layouts.cpp output_lock.cpp)
target_include_directories(pendular_store PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pendular_store PUBLIC pendular_engine pendular_safe_files hdf5::hdf5 PRIVATE pendular_warnings)

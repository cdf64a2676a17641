add_subdirectory(sg)
add_subdirectory(examples)
add_subdirectory(viewer)

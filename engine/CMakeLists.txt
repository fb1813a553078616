# engine/: anatomy, geometry, FE. C++20 + Eigen only: no Qt, no VTK.
add_subdirectory(anatomy)
add_subdirectory(geometry)
add_subdirectory(fe)
add_subdirectory(io)
add_subdirectory(project)

add_library(spine_engine INTERFACE)
target_link_libraries(spine_engine INTERFACE spine_anatomy spine_geometry spine_fe spine_io_mesh
    spine_io_radiograph spine_project)
add_library(spine::engine ALIAS spine_engine)

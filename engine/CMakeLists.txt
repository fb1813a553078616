# engine/: anatomy, geometry, the FE core, the spine cases on it, I/O and the project document.
# C++20 + Eigen (assimp, OpenCV, GDCM only inside engine/io): no Qt, no VTK. The floors and who may
# include whom: docs/architecture.md.
add_subdirectory(document)
add_subdirectory(anatomy)
add_subdirectory(geometry)
add_subdirectory(fe)
add_subdirectory(cases)
add_subdirectory(io)
add_subdirectory(project)

add_library(spine_engine INTERFACE)
target_link_libraries(spine_engine INTERFACE spine_document spine_anatomy spine_geometry spine_fe spine_cases spine_io_mesh
    spine_io_radiograph spine_project)
add_library(spine::engine ALIAS spine_engine)

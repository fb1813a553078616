# Procedural surface meshes of the template spine (signed distance fields + marching tetrahedra).
add_library(spine_geometry STATIC
    atlas_axis_solid.cpp
    implicit_solid.cpp
    level_solid.cpp
    marching_tetrahedra.cpp
    mesh_check.cpp
    mesh_decimate.cpp
    mesh_io.cpp
    pelvis_shapes.cpp
    sacrum_pelvis_solid.cpp
    sdf_primitives.cpp
    spine_mesh_cache.cpp
    spine_meshes.cpp
    tri_mesh.cpp
    vertebra_solid.cpp
)
add_library(spine::geometry ALIAS spine_geometry)
target_link_libraries(spine_geometry PUBLIC spine_anatomy Eigen3::Eigen)
spinelab_target_defaults(spine_geometry)

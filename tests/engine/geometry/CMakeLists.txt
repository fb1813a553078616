add_executable(test_geometry
    test_implicit_solid.cpp
    test_marching_tetrahedra.cpp
    test_mesh_check.cpp
    test_spine_mesh_cache.cpp
    test_spine_meshes.cpp
)
target_link_libraries(test_geometry PRIVATE spine::geometry GTest::gtest_main)
spinelab_target_defaults(test_geometry)
gtest_discover_tests(test_geometry TEST_PREFIX "geometry." DISCOVERY_TIMEOUT 60)

# Writes the default spine as OBJ files (for looking at it): spine_mesh_dump <out-dir> [cell mm]
add_executable(spine_mesh_dump spine_mesh_dump.cpp)
target_link_libraries(spine_mesh_dump PRIVATE spine::geometry)
spinelab_target_defaults(spine_mesh_dump)

find_package(benchmark QUIET)
if(benchmark_FOUND)
    add_executable(bench_meshes bench_meshes.cpp)
    target_link_libraries(bench_meshes PRIVATE spine::geometry benchmark::benchmark)
    spinelab_target_defaults(bench_meshes)
endif()

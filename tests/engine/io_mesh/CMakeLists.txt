# Scanned vertebra surfaces: import (assimp), repair, ICP registration, landmark extraction.
add_executable(test_io_mesh
    mesh_test_support.cpp
    test_icp.cpp
    test_landmark_extraction.cpp
    test_mesh_import.cpp
    test_mesh_repair.cpp
    test_scan_dimensions.cpp
    test_scanned_surface.cpp
    test_scanned_vertebra.cpp
)
target_link_libraries(test_io_mesh PRIVATE spine::io_mesh GTest::gtest_main)
spinelab_target_defaults(test_io_mesh)
gtest_discover_tests(test_io_mesh TEST_PREFIX "io_mesh." DISCOVERY_TIMEOUT 60)

# What the CLI tests share (cli_test_support.h): the in-process runner and a per-test directory.
add_library(spinelab_cli_test_support STATIC cli_test_support.cpp cli_test_support.h)
target_include_directories(spinelab_cli_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spinelab_cli_test_support PUBLIC spine::cli GTest::gtest)
spinelab_target_defaults(spinelab_cli_test_support)

# spinelab-cli commands run in-process (spine::cli) and checked against the engine.
add_executable(test_cli_anatomy test_cli_anatomy.cpp)
target_link_libraries(test_cli_anatomy PRIVATE spinelab_cli_test_support
    nlohmann_json::nlohmann_json GTest::gtest_main)
spinelab_target_defaults(test_cli_anatomy)
gtest_discover_tests(test_cli_anatomy TEST_PREFIX "cli." DISCOVERY_TIMEOUT 30)

# spinelab-cli new-project / cases / run (docs/project.md), against the engine's own solve.
add_executable(test_cli_project test_cli_project.cpp)
target_link_libraries(test_cli_project PRIVATE spinelab_cli_test_support
    nlohmann_json::nlohmann_json GTest::gtest_main)
spinelab_target_defaults(test_cli_project)
gtest_discover_tests(test_cli_project TEST_PREFIX "cli." DISCOVERY_TIMEOUT 60)

# spinelab-cli export-surfaces: a project with a scanned level, against the engine's registration.
add_executable(test_cli_surfaces test_cli_surfaces.cpp)
target_link_libraries(test_cli_surfaces PRIVATE spinelab_cli_test_support spine::project
    spine::io_mesh nlohmann_json::nlohmann_json GTest::gtest_main)
spinelab_target_defaults(test_cli_surfaces)
gtest_discover_tests(test_cli_surfaces TEST_PREFIX "cli." DISCOVERY_TIMEOUT 60)

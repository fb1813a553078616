# engine/project and the case tools it relies on (case JSON round trip, validation, solve control,
# result tables), checked against exact round trips, the solver and the results themselves.
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(spine_project_tests
    case_json_test.cpp
    case_validation_test.cpp
    project_test.cpp
    results_test.cpp
    surface_export_test.cpp
)
target_link_libraries(spine_project_tests PRIVATE spine::project spine::cases spine::io_mesh GTest::gtest_main
    nlohmann_json::nlohmann_json)
spinelab_target_defaults(spine_project_tests)
gtest_discover_tests(spine_project_tests TEST_PREFIX "project." DISCOVERY_TIMEOUT 60)

# Tests of engine/fe against analytic solutions and published data.
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(spine_fe_tests
    beam_analytic_test.cpp
    case_test.cpp
    dynamics_test.cpp
    follower_load_test.cpp
    model_test.cpp
    spine_model_test.cpp
)
target_link_libraries(spine_fe_tests PRIVATE spine::fe GTest::gtest_main nlohmann_json::nlohmann_json)
spinelab_target_defaults(spine_fe_tests)
gtest_discover_tests(spine_fe_tests DISCOVERY_TIMEOUT 60)

# The real-time steps allocate nothing: this executable replaces global operator new/delete.
add_executable(spine_fe_alloc_tests no_allocation_test.cpp)
target_link_libraries(spine_fe_alloc_tests PRIVATE spine::fe GTest::gtest_main)
spinelab_target_defaults(spine_fe_alloc_tests)
gtest_discover_tests(spine_fe_alloc_tests DISCOVERY_TIMEOUT 60)

# spinelab-cli solve / export-model as a separate process (full builds only).
if(NOT SPINELAB_ENGINE_ONLY)
    add_executable(spine_fe_cli_tests cli_test.cpp)
    target_link_libraries(spine_fe_cli_tests PRIVATE spine::fe GTest::gtest_main
        nlohmann_json::nlohmann_json)
    target_compile_definitions(spine_fe_cli_tests PRIVATE
        SPINELAB_CLI="$<TARGET_FILE:spinelab-cli>")
    add_dependencies(spine_fe_cli_tests spinelab-cli)
    spinelab_target_defaults(spine_fe_cli_tests)
    gtest_discover_tests(spine_fe_cli_tests DISCOVERY_TIMEOUT 60)
endif()

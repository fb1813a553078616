# Tests of engine/cases: the spine's beam model (disc stiffness by beam analogy, the chapter's
# discretisation, the block solver on the spine), the shipped load cases and the results files.
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(spine_cases_tests
    case_rules_test.cpp
    case_test.cpp
    grab_test.cpp
    model_test.cpp
    spine_model_test.cpp
)
target_link_libraries(spine_cases_tests PRIVATE spine::cases GTest::gtest_main
    nlohmann_json::nlohmann_json)
spinelab_target_defaults(spine_cases_tests)
gtest_discover_tests(spine_cases_tests DISCOVERY_TIMEOUT 60)

# spinelab-cli solve / export-model as a separate process (full builds only).
if(NOT SPINELAB_ENGINE_ONLY)
    add_executable(spine_cases_cli_tests cli_test.cpp)
    target_link_libraries(spine_cases_cli_tests PRIVATE spine::cases GTest::gtest_main
        nlohmann_json::nlohmann_json)
    target_compile_definitions(spine_cases_cli_tests PRIVATE
        SPINELAB_CLI="$<TARGET_FILE:spinelab-cli>")
    add_dependencies(spine_cases_cli_tests spinelab-cli)
    spinelab_target_defaults(spine_cases_cli_tests)
    gtest_discover_tests(spine_cases_cli_tests DISCOVERY_TIMEOUT 60)
endif()

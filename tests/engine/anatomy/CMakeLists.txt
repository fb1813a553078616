add_executable(test_anatomy
    test_anatomy_rules.cpp
    test_coronal_curves.cpp
    test_csv_table.cpp
    test_spec_json.cpp
    test_spine_builder.cpp
    test_subject_scaling.cpp
    test_template_data.cpp
)
target_link_libraries(test_anatomy PRIVATE spine::anatomy GTest::gtest_main)
target_compile_definitions(test_anatomy PRIVATE
    SPINELAB_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/resources/data")
spinelab_target_defaults(test_anatomy)
gtest_discover_tests(test_anatomy TEST_PREFIX "anatomy." DISCOVERY_TIMEOUT 30)

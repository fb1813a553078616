# engine/document (reader messages, exact decimals, atomic writes) and every format written
# through it. The golden test writes a corpus of
# documents (the shipped load cases, the default spine and project, and seeded random spines,
# cases, radiograph studies, projects and results) and compares each byte for byte with the files
# in golden/; SPINELAB_WRITE_GOLDEN=<dir> writes the corpus there instead.
add_executable(spine_document_tests
    document_test.cpp
)
target_link_libraries(spine_document_tests PRIVATE spine::document GTest::gtest_main)
spinelab_target_defaults(spine_document_tests)
gtest_discover_tests(spine_document_tests TEST_PREFIX "document." DISCOVERY_TIMEOUT 30)

add_executable(spine_document_golden_tests
    document_formats_test.cpp
    document_golden_test.cpp
)
target_link_libraries(spine_document_golden_tests PRIVATE spine::project spine::cases
    spine::io_radiograph spine::anatomy GTest::gtest_main)
target_compile_definitions(spine_document_golden_tests PRIVATE
    SPINELAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    SPINELAB_SOURCE_CASES_DIR="${PROJECT_SOURCE_DIR}/resources/cases")
spinelab_target_defaults(spine_document_golden_tests)
gtest_discover_tests(spine_document_golden_tests TEST_PREFIX "document." DISCOVERY_TIMEOUT 60)

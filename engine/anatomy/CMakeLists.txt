add_library(spine_anatomy STATIC
    anatomy_rules.cpp
    csv_table.cpp
    level.cpp
    measures.cpp
    spine_anatomy.cpp
    spine_builder.cpp
    spec_json.cpp
    spine_spec.cpp
    subject_scaling.cpp
    template_data.cpp
    vertebra_dimensions.cpp
)
add_library(spine::anatomy ALIAS spine_anatomy)
target_include_directories(spine_anatomy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spine_anatomy PUBLIC spine_document Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(spine_anatomy PRIVATE
    SPINELAB_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/resources/data"
    SPINELAB_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/spinelab/data")
spinelab_target_defaults(spine_anatomy)

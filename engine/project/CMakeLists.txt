# engine/project: the SpineLab project document (spine, load cases, snapshots, sessions, offline
# results) as one JSON file. C++20 only: no Qt, no VTK.
add_library(spine_project STATIC
    project.cpp
    surface_export.cpp
)
add_library(spine::project ALIAS spine_project)
target_include_directories(spine_project PUBLIC ${PROJECT_SOURCE_DIR})
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(spine_project PUBLIC spine_cases spine_fe spine_anatomy spine_io_radiograph
    spine_io_mesh spine_geometry spine_document nlohmann_json::nlohmann_json)
spinelab_target_defaults(spine_project)
# Where the shipped load cases are when the data directory has no "cases" beside it.
target_compile_definitions(spine_project PRIVATE
    SPINELAB_SOURCE_CASES_DIR="${PROJECT_SOURCE_DIR}/resources/cases"
    SPINELAB_INSTALLED_CASES_DIR="${CMAKE_INSTALL_FULL_DATADIR}/spinelab/cases")

# engine/cases: the spine on the beam FE core. The spine's beam model (discs, ligaments, rigid
# vertebrae) and its material parameters, load cases (format, validation, solve), results and
# their files. Builds on engine/anatomy and engine/fe.
add_library(spine_cases STATIC
    case_results_io.cpp
    case_rules.cpp
    case_validation.cpp
    spine_case.cpp
    spine_fe_model.cpp
    spine_fe_parameters.cpp
    spine_fe_results.cpp
)
add_library(spine::cases ALIAS spine_cases)
target_include_directories(spine_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spine_cases PUBLIC spine_fe spine_anatomy spine_document Eigen3::Eigen
    nlohmann_json::nlohmann_json)
spinelab_target_defaults(spine_cases)

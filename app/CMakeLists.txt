# app/: the executables. `spinelab` (Qt6 + VTK workstation) and `spinelab-cli` (engine only).

# The workstation's window, dialogs and batch modes, as a library so the GUI tests can drive
# them in-process. (translations/ runs lupdate over spine_widgets, spinelab_app and spinelab.)
add_library(spinelab_app STATIC
    autosave.cpp
    autosave.h
    language.cpp
    language.h
    main_window.cpp
    main_window.h
    main_window_cases.cpp
    main_window_results.cpp
    radiograph_tools.cpp
    radiograph_tools.h
    screenshot_mode.cpp
    screenshot_mode.h
    solve_runner.cpp
    solve_runner.h
    spec_change_command.cpp
    spec_change_command.h
    spine_document.cpp
    spine_document.h
    spine_loading.cpp
    spine_loading.h
)
add_library(spine::app ALIAS spinelab_app)
target_include_directories(spinelab_app PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(spinelab_app PROPERTIES AUTOMOC ON)
target_link_libraries(spinelab_app PUBLIC spine::widgets spine::engine Qt6::Widgets)
target_compile_definitions(spinelab_app PRIVATE
    SPINELAB_VERSION="${PROJECT_VERSION}"
    SPINELAB_VTK_VERSION="${VTK_VERSION}")
spinelab_target_defaults(spinelab_app)

qt_add_executable(spinelab main.cpp)
set_target_properties(spinelab PROPERTIES AUTOMOC ON AUTORCC ON)
target_sources(spinelab PRIVATE spinelab.qrc)
target_link_libraries(spinelab PRIVATE spinelab_app)
target_compile_definitions(spinelab PRIVATE SPINELAB_VERSION="${PROJECT_VERSION}")
spinelab_target_defaults(spinelab)

# Headless tools: engine only, no Qt and no VTK. The subcommands live in a library (spine::cli) so
# tests can run them in-process through spine::app::cli::runCli(); add new commands to it and to the
# dispatch table in cli/cli_command.cpp.
add_library(spinelab_cli STATIC
    cli/case_commands.cpp
    cli/case_commands.h
    cli/cli_command.cpp
    cli/cli_command.h
    cli/customise_command.cpp
    cli/customise_command.h
    cli/export_model_command.cpp
    cli/export_model_command.h
    cli/info_command.cpp
    cli/info_command.h
    cli/measure_command.cpp
    cli/measure_command.h
    cli/project_command.cpp
    cli/project_command.h
    cli/solve_command.cpp
    cli/solve_command.h
    cli/surfaces_command.cpp
    cli/surfaces_command.h
)
add_library(spine::cli ALIAS spinelab_cli)
target_include_directories(spinelab_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spinelab_cli PUBLIC spine::engine PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(spinelab_cli PRIVATE SPINELAB_VERSION="${PROJECT_VERSION}")
spinelab_target_defaults(spinelab_cli)

add_executable(spinelab-cli cli/main.cpp)
target_link_libraries(spinelab-cli PRIVATE spine::cli)
spinelab_target_defaults(spinelab-cli)

install(TARGETS spinelab spinelab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# spinelab-cli project commands (new-project, cases, run, export-surfaces): included by app/CMakeLists.txt.
target_sources(spinelab_cli PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/project_command.cpp
    ${CMAKE_CURRENT_LIST_DIR}/project_command.h
    ${CMAKE_CURRENT_LIST_DIR}/surfaces_command.cpp
    ${CMAKE_CURRENT_LIST_DIR}/surfaces_command.h
)

# Layering (docs/architecture.md): each folder includes only the floors below it; engine/ and
# haptics/ never include Qt or VTK headers; third-party I/O libraries only inside engine/io.
add_test(NAME layering.each_folder_includes_only_the_floors_below
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
add_test(NAME layering.check_detects_every_broken_rule
    COMMAND ${CMAKE_COMMAND} -DBROKEN_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering/broken
            -DCHECK_SCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake
            -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_detects_violations.cmake)

add_subdirectory(engine/anatomy)
add_subdirectory(engine/geometry)
add_subdirectory(engine/fe)
add_subdirectory(engine/cases)
add_subdirectory(engine/io_mesh)
add_subdirectory(engine/io_radiograph)
add_subdirectory(engine/project)
add_subdirectory(engine/document)
if(NOT SPINELAB_ENGINE_ONLY)
    add_subdirectory(gui)
    add_subdirectory(cli)
endif()

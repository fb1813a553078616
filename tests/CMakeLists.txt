# Layering: engine/ and haptics/ never include Qt or VTK headers.
add_test(NAME layering.engine_and_haptics_have_no_qt_or_vtk
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)

add_subdirectory(engine/anatomy)
add_subdirectory(engine/geometry)
add_subdirectory(engine/fe)
add_subdirectory(engine/io_mesh)
add_subdirectory(engine/io_radiograph)
add_subdirectory(engine/project)
if(NOT SPINELAB_ENGINE_ONLY)
    add_subdirectory(gui)
    add_subdirectory(cli)
endif()

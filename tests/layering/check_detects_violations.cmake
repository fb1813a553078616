# The layering check must fail on a tree that breaks each rule, naming each broken line: runs
# check_layers.cmake on tests/layering/broken and looks for every expected complaint.
execute_process(
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${BROKEN_DIR} -DPARTIAL=ON -P ${CHECK_SCRIPT}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
    message(FATAL_ERROR "the layering check passed a tree that breaks its rules:\n${out}${err}")
endif()
set(expected
    "engine/anatomy/uses_assimp.h: #include <assimp/scene.h>  (third-party I/O libraries only in engine/io/*.cpp)"
    "engine/document/uses_anatomy.h: #include \"engine/anatomy/spine_spec.h\"  (engine/document may not include engine/anatomy)"
    "engine/fe/uses_anatomy.h: #include \"engine/anatomy/level.h\"  (engine/fe may not include engine/anatomy)"
    "engine/fe/uses_anatomy.h: #include <QWidget>  (no Qt or VTK in engine/fe)"
    "haptics/uses_widgets.cpp: #include \"widgets/spine_view.h\"  (haptics may not include widgets)"
    "widgets/uses_app.h: #include \"app/main_window.h\"  (widgets may not include app)"
    "widgets/uses_app.h: #include \"haptics/servo_loop.h\"  (widgets may not include haptics)")
foreach(e IN LISTS expected)
    string(FIND "${out}" "${e}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "the layering check did not report\n  ${e}\nIt said:\n${out}${err}")
    endif()
endforeach()
string(FIND "${out}" "engine/fe/fe_model.h" allowedReported)
if(NOT allowedReported EQUAL -1)
    message(FATAL_ERROR "the layering check refused an allowed include:\n${out}")
endif()
list(LENGTH expected n)
message(STATUS "layering check reports all ${n} broken rules of the example tree")

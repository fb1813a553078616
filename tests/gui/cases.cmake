# Load cases, projects, solving, autosave and recovery (issue 4).
add_executable(spinelab_cases_tests test_cases_gui.cpp)
set_target_properties(spinelab_cases_tests PROPERTIES AUTOMOC ON)
target_link_libraries(spinelab_cases_tests PRIVATE spinelab_gui_test_window)
spinelab_target_defaults(spinelab_cases_tests)
foreach(_case
        shippedCasesAndPresets underConstrainedCaseIsExplainedNotSolved buildSolveUndoSaveReopen
        solveCanBeCancelled olderSpineFileIsConverted brokenFilesRefusedAndUntouched
        autosaveAndRecovery draggingAForceIsOneUndoStep snapshotsRestoreTheSpine
        pickedSurfacePointSetsTheForcePoint sideBendingIsSavedWithTheProject)
    add_test(NAME gui.cases.${_case}
        COMMAND ${SPINELAB_XVFB} $<TARGET_FILE:spinelab_cases_tests> ${_case})
    set_tests_properties(gui.cases.${_case} PROPERTIES TIMEOUT 300 LABELS gui
        RESOURCE_LOCK xvfb ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endforeach()

# A scanned vertebra drawn in place of its template mesh, saved with the project (issue 3).
add_executable(spinelab_scanned_surface_tests test_scanned_surface_gui.cpp)
set_target_properties(spinelab_scanned_surface_tests PROPERTIES AUTOMOC ON)
target_link_libraries(spinelab_scanned_surface_tests PRIVATE spine::app Qt6::Test)
spinelab_target_defaults(spinelab_scanned_surface_tests)
foreach(_case
        scanIsDrawnInPlaceOfTheTemplateAsOneUndoableEdit
        scanIsSavedAndDrawnAgainWhenTheProjectOpens
        useTemplateSurfaceIsOneUndoableStep
        movedOrChangedScanFileIsReportedAndTheReferenceKept)
    add_test(NAME gui.scanned.${_case}
        COMMAND ${SPINELAB_XVFB} $<TARGET_FILE:spinelab_scanned_surface_tests> ${_case})
    set_tests_properties(gui.scanned.${_case} PROPERTIES TIMEOUT 240 LABELS gui
        RESOURCE_LOCK xvfb ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endforeach()

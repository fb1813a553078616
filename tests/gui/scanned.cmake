# A scanned vertebra drawn in place of its template mesh, saved with the project (issue 3).
add_executable(spinelab_scanned_surface_tests test_scanned_surface_gui.cpp)
set_target_properties(spinelab_scanned_surface_tests PROPERTIES AUTOMOC ON)
target_link_libraries(spinelab_scanned_surface_tests PRIVATE spinelab_gui_test_window)
spinelab_target_defaults(spinelab_scanned_surface_tests)
spinelab_add_gui_tests(spinelab_scanned_surface_tests scanned 240
    scanIsDrawnInPlaceOfTheTemplateAsOneUndoableEdit
    scanIsSavedAndDrawnAgainWhenTheProjectOpens
    useTemplateSurfaceIsOneUndoableStep
    movedOrChangedScanFileIsReportedAndTheReferenceKept
    exportSurfacesWritesTheScanAndAsksBeforeReplacing)

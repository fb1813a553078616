# Results view and panel (issue 4): deformed spine, ghost, colour by displacement, constraint and
# load glyphs with arrow dragging, results tables, plots and their export. Under Xvfb.
find_package(Qt6 REQUIRED COMPONENTS Svg)
add_executable(spinelab_results_tests test_results_gui.cpp)
set_target_properties(spinelab_results_tests PROPERTIES AUTOMOC ON)
target_link_libraries(spinelab_results_tests PRIVATE spine::widgets Qt6::Test Qt6::Svg)
target_compile_definitions(spinelab_results_tests PRIVATE
    SPINELAB_CASES_DIR="${PROJECT_SOURCE_DIR}/resources/cases"
    SPINELAB_SCREENS_DIR="${PROJECT_BINARY_DIR}/screens")
spinelab_target_defaults(spinelab_results_tests)
spinelab_add_gui_tests(spinelab_results_tests results 240
    deformedPosesPureTranslationAndRotation magnifiedPoseScalesMotion
    tablesEqualEngineResults solveFailureShowsEngineMessage translationPlotOnePointPerFrame
    discForcePlotAtCurrentFrame csvExportReadsBackAndRefusesOverwrite plotExportPngAndSvg
    displayOptionsSignal overlaysOffByDefault deformedViewMovesLevelsAndGhost
    colourByDisplacementAndScalarBar constraintAndLoadGlyphs loadArrowDragEmitsVector
    loadArrowClickEmitsPicked screenshots)

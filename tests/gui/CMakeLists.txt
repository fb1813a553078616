# GUI and executable tests. GUI tests run under Xvfb (Mesa llvmpipe, OpenGL 4.5): QOpenGLWidget
# cannot make a context on QT_QPA_PLATFORM=offscreen.
find_package(Qt6 REQUIRED COMPONENTS Test)
find_program(XVFB_RUN xvfb-run REQUIRED)
set(SPINELAB_XVFB ${XVFB_RUN} -a -s "-screen 0 1600x1000x24")
set(SPINELAB_GUI_BASELINES ${CMAKE_CURRENT_SOURCE_DIR}/baselines)
# The main-window fixture the GUI tests share (gui_test_window.h): the default spine, a window on it
# per test, message boxes, file helpers, main(). The tool groups' fragments link it too.
add_library(spinelab_gui_test_window STATIC gui_test_window.cpp gui_test_window.h)
target_include_directories(spinelab_gui_test_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spinelab_gui_test_window PUBLIC spine::app Qt6::Test)
spinelab_target_defaults(spinelab_gui_test_window)
# One ctest entry per QTest function of `target` (the functions after the timeout), so failures
# name what broke: gui.<group>.<function>, or gui.<function> where group is "". Under Xvfb; the
# Xvfb tests take turns (see below).
function(spinelab_add_gui_tests target group timeout)
    foreach(_case IN LISTS ARGN)
        if(group STREQUAL "")
            set(_name gui.${_case})
        else()
            set(_name gui.${group}.${_case})
        endif()
        add_test(NAME ${_name} COMMAND ${SPINELAB_XVFB} $<TARGET_FILE:${target}> ${_case})
        set_tests_properties(${_name} PROPERTIES TIMEOUT ${timeout} LABELS gui
            RESOURCE_LOCK xvfb ENVIRONMENT "QT_QPA_PLATFORM=xcb")
    endforeach()
endfunction()
# Load cases, projects, solving, autosave and recovery.
add_executable(spinelab_cases_tests test_cases_gui.cpp)
set_target_properties(spinelab_cases_tests PROPERTIES AUTOMOC ON)
target_link_libraries(spinelab_cases_tests PRIVATE spinelab_gui_test_window)
spinelab_target_defaults(spinelab_cases_tests)
spinelab_add_gui_tests(spinelab_cases_tests cases 300
    shippedCasesAndPresets underConstrainedCaseIsExplainedNotSolved buildSolveUndoSaveReopen
    solveCanBeCancelled olderSpineFileIsConverted brokenFilesRefusedAndUntouched
    autosaveAndRecovery draggingAForceIsOneUndoStep snapshotsRestoreTheSpine
    pickedSurfacePointSetsTheForcePoint sideBendingIsSavedWithTheProject
    materialParametersBelongToTheProject)

# Results view and panel: deformed spine, ghost, colour by displacement, constraint and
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

# Radiograph panel and scanned-vertebra import: synthetic radiographs of a known spine
# are drawn with OpenCV (tests/engine/io_radiograph/synthetic_radiograph.cpp) and clicked through.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(spinelab_radiograph_tests
    test_radiograph_gui.cpp
    ${PROJECT_SOURCE_DIR}/tests/engine/io_radiograph/synthetic_radiograph.cpp
)
set_target_properties(spinelab_radiograph_tests PROPERTIES AUTOMOC ON)
target_include_directories(spinelab_radiograph_tests PRIVATE
    ${PROJECT_SOURCE_DIR}/tests/engine/io_radiograph)
target_include_directories(spinelab_radiograph_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(spinelab_radiograph_tests PRIVATE spinelab_gui_test_window ${OpenCV_LIBS})
spinelab_target_defaults(spinelab_radiograph_tests)
spinelab_add_gui_tests(spinelab_radiograph_tests radiographs 240
    toolsAddMenuActionsAndDock markedRadiographsGiveKnownCobbAndFit
    badInputsAreRefusedAndNothingIsLost studySavesAndReloadsWithMarks
    scannedVertebraImportAppliesOneUndoableEdit scanImportRefusesBadFiles
    patientPanelShowsNormalRangesAndBending)

# A scanned vertebra drawn in place of its template mesh, saved with the project.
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

add_executable(spinelab_gui_tests
    image_compare.cpp
    image_compare.h
    test_spine_gui.cpp
)
set_target_properties(spinelab_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(spinelab_gui_tests PRIVATE spinelab_gui_test_window)
target_compile_definitions(spinelab_gui_tests PRIVATE
    SPINELAB_GUI_BASELINES="${SPINELAB_GUI_BASELINES}")
spinelab_target_defaults(spinelab_gui_tests)

spinelab_add_gui_tests(spinelab_gui_tests "" 240
    mainWindowRendersSpine
    baselineAnterior baselineLeft baselinePosterior baselineSuperior
    clickSelectsLevelInTree treeSelectionHighlightsInView discPickAndProperties
    standardViewCameras mouseRotatesPansAndZooms screenshotWritesPng
    settingsRestoreLayoutAndToggles openGlCheckExplainsOffscreen)

# Patient template customisation: document, undo, dimension table, patient panel, files.
add_executable(spinelab_customisation_tests test_customisation_gui.cpp)
set_target_properties(spinelab_customisation_tests PROPERTIES AUTOMOC ON)
target_link_libraries(spinelab_customisation_tests PRIVATE spinelab_gui_test_window)
spinelab_target_defaults(spinelab_customisation_tests)
spinelab_add_gui_tests(spinelab_customisation_tests customisation 240
    dimensionEditChangesSpineAndView impossibleDimensionRefused undoRedoRestoresExactly
    coronalCurveThroughPanelIsMeasured sagittalRequestedAndMeasured
    saveAndReopenGiveIdenticalSpec corruptFileRefusedAndUntouched quitWithUnsavedChangesAsks)

# The executables, as a user runs them.
set(_shot ${CMAKE_CURRENT_BINARY_DIR}/cli_screenshot_left.png)
add_test(NAME gui.spinelab_screenshot_left
    COMMAND ${CMAKE_COMMAND}
        "-DCOMMAND=${XVFB_RUN}|-a|-s|-screen 0 1600x1000x24|$<TARGET_FILE:spinelab>|--screenshot|${_shot}|--view|left|--size|640x480"
        -DEXPECT_RC=0 -DPNG=${_shot} -DPNG_WIDTH=640 -DPNG_HEIGHT=480
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
add_test(NAME gui.spinelab_bad_view_fails
    COMMAND ${CMAKE_COMMAND}
        "-DCOMMAND=${XVFB_RUN}|-a|-s|-screen 0 1600x1000x24|$<TARGET_FILE:spinelab>|--screenshot|${_shot}|--view|sideways"
        -DEXPECT_RC=2 "-DEXPECT_STDERR=Unknown view \"sideways\""
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
add_test(NAME gui.spinelab_unwritable_output_fails
    COMMAND ${CMAKE_COMMAND}
        "-DCOMMAND=${XVFB_RUN}|-a|-s|-screen 0 1600x1000x24|$<TARGET_FILE:spinelab>|--screenshot|/nonexistent-dir/x.png"
        -DEXPECT_RC=1 "-DEXPECT_STDERR=does not exist"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
add_test(NAME gui.spinelab_missing_project_fails
    COMMAND ${CMAKE_COMMAND}
        "-DCOMMAND=${XVFB_RUN}|-a|-s|-screen 0 1600x1000x24|$<TARGET_FILE:spinelab>|--screenshot|${_shot}|/nonexistent-project.json"
        -DEXPECT_RC=1 "-DEXPECT_STDERR=does not exist"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_project.json
    "{\"format\": \"spinelab-spine\", \"sagittal_deg\": {\"lumbar_lordosis\": \"steep\"}}\n")
add_test(NAME gui.spinelab_bad_project_fails
    COMMAND ${CMAKE_COMMAND}
        "-DCOMMAND=${XVFB_RUN}|-a|-s|-screen 0 1600x1000x24|$<TARGET_FILE:spinelab>|--screenshot|${_shot}|${CMAKE_CURRENT_BINARY_DIR}/bad_project.json"
        -DEXPECT_RC=1 "-DEXPECT_STDERR=lumbar_lordosis"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
set(_window_shot ${CMAKE_CURRENT_BINARY_DIR}/cli_screenshot_window.png)
add_test(NAME gui.spinelab_screenshot_whole_window
    COMMAND ${CMAKE_COMMAND}
        "-DCOMMAND=${XVFB_RUN}|-a|-s|-screen 0 1600x1000x24|$<TARGET_FILE:spinelab>|--screenshot|${_window_shot}|--view|posterior|--size|1280x800|--whole-window|--landmarks"
        -DEXPECT_RC=0 -DPNG=${_window_shot} -DPNG_WIDTH=1280 -DPNG_HEIGHT=800
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
add_test(NAME gui.spinelab_unknown_option_fails
    COMMAND ${CMAKE_COMMAND}
        -DCOMMAND=$<TARGET_FILE:spinelab>|--frobnicate
        -DEXPECT_RC=2 "-DEXPECT_STDERR=Unknown option"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
add_test(NAME gui.spinelab_offscreen_says_no_opengl
    COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
        ${CMAKE_COMMAND}
        -DCOMMAND=$<TARGET_FILE:spinelab>|--screenshot|${_shot}
        -DEXPECT_RC=1 "-DEXPECT_STDERR=cannot show OpenGL views"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
add_test(NAME gui.spinelab_version COMMAND $<TARGET_FILE:spinelab> --version)
set_tests_properties(gui.spinelab_version PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen" PASS_REGULAR_EXPRESSION "SpineLab ${PROJECT_VERSION}")

add_test(NAME cli.info COMMAND $<TARGET_FILE:spinelab-cli> info)
set_tests_properties(cli.info PROPERTIES PASS_REGULAR_EXPRESSION "L5-S1.*")
add_test(NAME cli.version COMMAND $<TARGET_FILE:spinelab-cli> --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "spinelab-cli ${PROJECT_VERSION}")
add_test(NAME cli.unknown_command_fails
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:spinelab-cli>|frobnicate
        -DEXPECT_RC=2 "-DEXPECT_STDERR=unknown command 'frobnicate'"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)

# `xvfb-run -a` picks a free display number, but two started at the same moment can pick the same
# one: under `ctest -j` the Xvfb tests take turns.
set_tests_properties(
    gui.spinelab_screenshot_left gui.spinelab_bad_view_fails gui.spinelab_unwritable_output_fails
    gui.spinelab_missing_project_fails gui.spinelab_bad_project_fails
    gui.spinelab_screenshot_whole_window
    PROPERTIES RESOURCE_LOCK xvfb LABELS gui TIMEOUT 240)

# One home for each rule: the workstation's tables and spinelab-cli refuse the same values alike.
add_executable(spinelab_rules_tests test_rules_gui.cpp)
set_target_properties(spinelab_rules_tests PROPERTIES AUTOMOC ON)
target_link_libraries(spinelab_rules_tests PRIVATE spinelab_gui_test_window spine::cli)
spinelab_target_defaults(spinelab_rules_tests)
spinelab_add_gui_tests(spinelab_rules_tests rules 240
    loadValuesAreJudgedAlikeByTableAndCli prescribedValuesAreJudgedAlikeByTableAndCli
    dimensionsAreJudgedAlikeByTableAndCustomise)

# The display layers of SpineView, each on a real renderer (GoogleTest under Xvfb; one ctest entry
# per layer): gui.layers.<Layer>.
add_executable(spinelab_view_layer_tests
    view_layers/layer_test_scene.cpp
    view_layers/layer_test_scene.h
    view_layers/layer_tests_main.cpp
    view_layers/test_anatomy_layer.cpp
    view_layers/test_boundary_condition_layer.cpp
    view_layers/test_results_layer.cpp
    view_layers/test_spine_view_layer.cpp
)
target_include_directories(spinelab_view_layer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/view_layers)
target_link_libraries(spinelab_view_layer_tests PRIVATE spine::widgets Qt6::Test GTest::gtest)
vtk_module_autoinit(TARGETS spinelab_view_layer_tests MODULES ${VTK_LIBRARIES})
spinelab_target_defaults(spinelab_view_layer_tests)
foreach(_suite SpineViewLayer AnatomyLayer BoundaryConditionLayer ResultsLayer)
    add_test(NAME gui.layers.${_suite}
        COMMAND ${SPINELAB_XVFB} $<TARGET_FILE:spinelab_view_layer_tests> --gtest_filter=${_suite}.*)
    set_tests_properties(gui.layers.${_suite} PROPERTIES TIMEOUT 240 LABELS gui
        RESOURCE_LOCK xvfb ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endforeach()

# Radiograph panel and scanned-vertebra import (issue 3): synthetic radiographs of a known spine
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

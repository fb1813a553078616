find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(GDCM REQUIRED)
add_executable(test_io_radiograph
    synthetic_radiograph.cpp
    test_biplanar_fit.cpp
    test_cobb_from_marks.cpp
    test_edge_snap.cpp
    test_radiograph_io.cpp
    test_radiograph_study.cpp
)
target_include_directories(test_io_radiograph SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(test_io_radiograph PRIVATE spine::io_radiograph spine::anatomy
    ${OpenCV_LIBS} gdcmMSFF GTest::gtest_main)
spinelab_target_defaults(test_io_radiograph)
gtest_discover_tests(test_io_radiograph TEST_PREFIX "io_radiograph." DISCOVERY_TIMEOUT 60)

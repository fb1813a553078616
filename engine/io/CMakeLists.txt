# engine/io: import of external data. Third-party libraries stay private to this directory: no
# header under engine/io includes them.

# --- Scanned vertebra surfaces: import (assimp), repair, ICP registration (nanoflann k-d tree),
# landmark extraction. assimp and nanoflann stay private.
find_package(assimp REQUIRED)
find_package(nanoflann QUIET)
if(NOT nanoflann_FOUND)
    message(FATAL_ERROR "spine_io_mesh needs nanoflann (k-d tree, header-only): "
                        "apt-get install libnanoflann-dev (packaging/install-deps.sh)")
endif()
add_library(spine_io_mesh STATIC
    icp.cpp
    icp_alignment.cpp
    icp_nearest.cpp
    landmark_extraction.cpp
    mesh_import.cpp
    mesh_import_level.cpp
    mesh_repair.cpp
    scan_dimensions.cpp
    scanned_surface.cpp
)
add_library(spine::io_mesh ALIAS spine_io_mesh)
target_link_libraries(spine_io_mesh
    PUBLIC spine_geometry spine_anatomy Eigen3::Eigen
    PRIVATE assimp::assimp nanoflann::nanoflann)
spinelab_target_defaults(spine_io_mesh)

# --- Radiographs: loading (OpenCV, GDCM), calibration, edge snapping, Cobb angles from marks,
# biplanar reconstruction. OpenCV and GDCM stay private: no header under engine/io includes them.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(GDCM REQUIRED)
add_library(spine_io_radiograph STATIC
    biplanar_fit.cpp
    cobb_from_marks.cpp
    dicom_reader.cpp
    dicom_writer.cpp
    edge_snap.cpp
    radiograph_calibration.cpp
    radiograph_image.cpp
    radiograph_loader.cpp
    radiograph_study.cpp
    radiograph_view.cpp
)
add_library(spine::io_radiograph ALIAS spine_io_radiograph)
target_include_directories(spine_io_radiograph SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(spine_io_radiograph
    PUBLIC spine_anatomy spine_document Eigen3::Eigen nlohmann_json::nlohmann_json
    PRIVATE ${OpenCV_LIBS} gdcmMSFF)
spinelab_target_defaults(spine_io_radiograph)

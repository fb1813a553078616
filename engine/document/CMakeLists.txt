# engine/document: what every document format shares (the bottom floor, below engine/anatomy):
# the reader with field paths for messages, exact decimals for values shown in mm or degrees,
# atomic file writes, file fingerprints and the unit constants. nlohmann_json and Eigen only.
find_package(nlohmann_json 3.10 REQUIRED)
add_library(spine_document STATIC
    atomic_write.cpp
    document_reader.cpp
    exact_decimal.cpp
    file_fingerprint.cpp
)
add_library(spine::document ALIAS spine_document)
target_include_directories(spine_document PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spine_document PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen)
spinelab_target_defaults(spine_document)

# Radiograph and scanned-vertebra tools (issue 3): the Radiographs dock and File-menu imports.
target_sources(spinelab_app PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/radiograph_tools.cpp
    ${CMAKE_CURRENT_LIST_DIR}/radiograph_tools.h
)

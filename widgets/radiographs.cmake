# Radiograph panel and scanned-vertebra import (issue 3).
target_sources(spine_widgets PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/radiograph_image_view.cpp
    ${CMAKE_CURRENT_LIST_DIR}/radiograph_image_view.h
    ${CMAKE_CURRENT_LIST_DIR}/radiograph_panel.cpp
    ${CMAKE_CURRENT_LIST_DIR}/radiograph_panel.h
)
target_sources(spine_widgets PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/scan_import_dialog.cpp
    ${CMAKE_CURRENT_LIST_DIR}/scan_import_dialog.h
)

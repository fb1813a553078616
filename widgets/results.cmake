# Results of a solved case: deformed poses for the 3D view, the results panel (tables, plots, export).
find_package(Qt6 REQUIRED COMPONENTS Charts Svg)
target_sources(spine_widgets PRIVATE
    results_panel.cpp
    results_panel.h
    results_poses.cpp
    results_poses.h
    results_table_model.cpp
    results_table_model.h
)
target_link_libraries(spine_widgets PUBLIC Qt6::Charts Qt6::Svg)

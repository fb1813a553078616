# widgets/: Qt6 + VTK views and panels. Reads engine types; never starts threads or touches devices.
find_package(Qt6 REQUIRED COMPONENTS Charts Svg)
add_library(spine_widgets STATIC
    case_editor.h
    case_panel.cpp
    case_panel.h
    clinical_measures_view.cpp
    clinical_measures_view.h
    coronal_curve_dialog.cpp
    coronal_curve_dialog.h
    dimension_table.cpp
    dimension_table.h
    dimension_table_model.cpp
    dimension_table_model.h
    fe_parameters_dialog.cpp
    fe_parameters_dialog.h
    gl_check.cpp
    gl_check.h
    model_tree.cpp
    model_tree.h
    patient_panel.cpp
    patient_panel.h
    properties_panel.cpp
    properties_panel.h
    radiograph_image_view.cpp
    radiograph_image_view.h
    radiograph_panel.cpp
    radiograph_panel.h
    results_panel.cpp
    results_panel.h
    results_poses.cpp
    results_poses.h
    results_table_model.cpp
    results_table_model.h
    scan_import_dialog.cpp
    scan_import_dialog.h
    spine_view.cpp
    spec_editor.h
    spine_view.h
    units.h
    view_layers/anatomy_layer.cpp
    view_layers/anatomy_layer.h
    view_layers/boundary_condition_layer.cpp
    view_layers/boundary_condition_layer.h
    view_layers/layer_props.cpp
    view_layers/layer_props.h
    view_layers/results_layer.cpp
    view_layers/results_layer.h
    view_layers/spine_view_layer.cpp
    view_layers/spine_view_layer.h
    view_layers/spine_view_scene.cpp
    view_layers/spine_view_scene.h
    vtk_view_widget.cpp
    vtk_view_widget.h
)
add_library(spine::widgets ALIAS spine_widgets)
target_include_directories(spine_widgets PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(spine_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(spine_widgets
    PUBLIC spine::engine Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL Qt6::Charts Qt6::Svg
           ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS spine_widgets MODULES ${VTK_LIBRARIES})
spinelab_target_defaults(spine_widgets)

# Load cases: the case panel (boundary conditions, loads, checks) and its editing interface.
target_sources(spine_widgets PRIVATE
    case_editor.h
    case_panel.cpp
    case_panel.h
)

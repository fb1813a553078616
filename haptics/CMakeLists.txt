# haptics/: device interface, 1 kHz loop, rigid/compliant stages. No Qt, no VTK. It builds on the FE
# core and the spine cases layer (level names, the spine's beam model), nothing more
# (docs/architecture.md).
add_library(spine_haptics INTERFACE)
target_link_libraries(spine_haptics INTERFACE spine::fe spine::cases)
add_library(spine::haptics ALIAS spine_haptics)

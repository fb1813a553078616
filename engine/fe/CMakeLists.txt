# engine/fe: the generic real-time geometrically nonlinear beam FE core (spec, compiled model,
# state, workspace, elements, assembler, integrators, block LDL^T). C++20 + Eigen only: it knows
# nothing of the spine (engine/cases builds spine models on it).
add_library(spine_fe STATIC
    beam_element.cpp
    block_ldlt.cpp
    block_ldlt_lanes.cpp
    fe_assembler.cpp
    fe_configuration.cpp
    fe_explicit_integrator.cpp
    fe_implicit_integrator.cpp
    fe_model.cpp
    fe_state.cpp
    fe_static_solver.cpp
    fe_workspace.cpp
    sparse_ldlt.cpp
    truss_element.cpp
)
add_library(spine::fe ALIAS spine_fe)
target_include_directories(spine_fe PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spine_fe PUBLIC Eigen3::Eigen)
# Eigen's sparse LDL^T keeps its per-column work arrays on the stack below this size, so a
# factorisation allocates nothing on the heap up to ~40,000 DOFs (private to this library's sources).
target_compile_definitions(spine_fe PRIVATE EIGEN_STACK_ALLOCATION_LIMIT=1048576)
spinelab_target_defaults(spine_fe)

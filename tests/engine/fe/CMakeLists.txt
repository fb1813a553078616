# Tests of the beam FE core (engine/fe) against analytic solutions and published data, on models
# built in the tests (the spine models are tested in tests/engine/cases).
add_executable(spine_fe_tests
    beam_analytic_test.cpp
    dynamics_test.cpp
    follower_load_test.cpp
    load_inputs_test.cpp
)
target_link_libraries(spine_fe_tests PRIVATE spine::fe GTest::gtest_main)
spinelab_target_defaults(spine_fe_tests)
gtest_discover_tests(spine_fe_tests DISCOVERY_TIMEOUT 60)

# The real-time steps allocate nothing: this executable replaces global operator new/delete.
add_executable(spine_fe_alloc_tests no_allocation_test.cpp)
target_link_libraries(spine_fe_alloc_tests PRIVATE spine::fe GTest::gtest_main)
spinelab_target_defaults(spine_fe_alloc_tests)
gtest_discover_tests(spine_fe_alloc_tests DISCOVERY_TIMEOUT 60)

# spinelab-bench: steps per second of the FE engine (a benchmark, not a test). With Google
# Benchmark installed (libbenchmark-dev) it also runs the steps as Google Benchmark benchmarks
# (spinelab-bench --gbench); the default output is the table.
add_executable(spinelab-bench spinelab_bench.cpp)
target_link_libraries(spinelab-bench PRIVATE spine::cases)
find_package(benchmark QUIET)
if(benchmark_FOUND)
    target_link_libraries(spinelab-bench PRIVATE benchmark::benchmark)
    target_compile_definitions(spinelab-bench PRIVATE SPINELAB_HAVE_GBENCH)
endif()
spinelab_target_defaults(spinelab-bench)

# Benchmarks (not tests): each prints comparable lines; see bench/README.md.
add_executable(boundlod_bench_read read_bench.cpp)
target_link_libraries(boundlod_bench_read PRIVATE boundlod benchmark::benchmark)
target_compile_definitions(boundlod_bench_read PRIVATE BOUNDLOD_DEFAULT_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")

# geom: predicates and small LPs.
add_executable(boundlod_bench_geom geom_bench.cpp)
target_include_directories(boundlod_bench_geom PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(boundlod_bench_geom PRIVATE boundlod benchmark::benchmark)

# benchmarks: see bench/README.md
add_executable(boundlod_bench_read read_bench.cpp)
target_link_libraries(boundlod_bench_read PRIVATE boundlod benchmark::benchmark)
target_compile_definitions(boundlod_bench_read PRIVATE BOUNDLOD_DEFAULT_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")

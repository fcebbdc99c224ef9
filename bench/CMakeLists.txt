# benchmarks: see bench/README.md

# geom: predicates and small LPs (owned by the geom module).
add_executable(geom_bench geom_bench.cpp)
target_include_directories(geom_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(geom_bench PRIVATE boundlod benchmark::benchmark)

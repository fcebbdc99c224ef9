# Benchmarks (not tests): each prints comparable lines; see bench/README.md.
add_executable(boundlod_bench_read read_bench.cpp)
target_link_libraries(boundlod_bench_read PRIVATE boundlod boundlod_options benchmark::benchmark)
target_compile_definitions(boundlod_bench_read PRIVATE BOUNDLOD_DEFAULT_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")

# geom: predicates and small LPs.
add_executable(boundlod_bench_geom geom_bench.cpp)
target_include_directories(boundlod_bench_geom PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(boundlod_bench_geom PRIVATE boundlod boundlod_options benchmark::benchmark)

# evaluate: one collapse evaluation per edge of a fresh mesh (timing, fast-path mix, options).
add_executable(boundlod_bench_evaluate evaluate_bench.cpp)
target_include_directories(boundlod_bench_evaluate PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(boundlod_bench_evaluate PRIVATE boundlod boundlod_options fmt::fmt)
target_compile_definitions(boundlod_bench_evaluate PRIVATE BOUNDLOD_DEFAULT_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")

# simplify: paper's Table 1, LOD chains against meshoptimizer in the same run, and scale.
add_executable(boundlod_bench_simplify simplify_bench.cpp)
target_link_libraries(boundlod_bench_simplify PRIVATE boundlod boundlod_options fmt::fmt meshoptimizer::meshoptimizer)
target_compile_definitions(boundlod_bench_simplify PRIVATE BOUNDLOD_DEFAULT_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")

# components: triangles for a guaranteed 2 % / 0.5 %, keeping components and not, beside meshoptimizer.
add_executable(boundlod_bench_components components_bench.cpp)
target_link_libraries(boundlod_bench_components PRIVATE boundlod boundlod_options fmt::fmt meshoptimizer::meshoptimizer)
target_compile_definitions(boundlod_bench_components PRIVATE BOUNDLOD_DEFAULT_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")

# certify: the certifier on bunny LODs beside CGAL (Debian libcgal-dev, bench only), and
# simplify(max_error) with and without certification.
add_executable(boundlod_bench_certify certify_bench.cpp)
target_link_libraries(boundlod_bench_certify PRIVATE boundlod boundlod_options fmt::fmt)
target_compile_definitions(boundlod_bench_certify PRIVATE BOUNDLOD_DEFAULT_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
find_package(CGAL QUIET)
if(CGAL_FOUND)
  target_link_libraries(boundlod_bench_certify PRIVATE CGAL::CGAL)
  target_compile_definitions(boundlod_bench_certify PRIVATE BOUNDLOD_BENCH_CGAL)
endif()

# chunk: a large generated binary PLY cut into chunks on disk (time, peak RSS); bench/chunk.sh.
add_executable(boundlod_bench_chunk chunk_bench.cpp)
target_include_directories(boundlod_bench_chunk PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(boundlod_bench_chunk PRIVATE boundlod boundlod_options fmt::fmt)

# region: the referee on seeded boxes of an input larger than memory (streamed) against its LOD;
# bench/chunk_huge.sh.
add_executable(boundlod_bench_region region_measure.cpp)
target_include_directories(boundlod_bench_region PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(boundlod_bench_region PRIVATE boundlod boundlod_options fmt::fmt)

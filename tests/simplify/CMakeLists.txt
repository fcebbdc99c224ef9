target_sources(boundlod_tests PRIVATE simplify_test.cpp texture_test.cpp)

target_sources(boundlod_tests PRIVATE generate_test.cpp)

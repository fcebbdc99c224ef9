target_sources(boundlod_tests PRIVATE evaluate_test.cpp)

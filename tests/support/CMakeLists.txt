target_sources(boundlod_tests PRIVATE models.cpp)

target_sources(boundlod_tests PRIVATE boxes_test.cpp evaluate_test.cpp stored_box_test.cpp)

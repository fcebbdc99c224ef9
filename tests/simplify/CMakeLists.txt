target_sources(boundlod_tests PRIVATE components_test.cpp edge_queue_test.cpp locality_test.cpp order_test.cpp simplify_test.cpp texture_test.cpp progress_test.cpp stages_test.cpp)

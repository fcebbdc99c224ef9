target_sources(boundlod_tests PRIVATE
  connectivity_test.cpp
  generate_test.cpp
  split_test.cpp
  model_stats_test.cpp
  topology_stats_test.cpp
  transform_test.cpp
)

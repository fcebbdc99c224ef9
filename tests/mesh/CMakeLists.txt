target_sources(boundlod_tests PRIVATE
  generate_test.cpp
  topology_stats_test.cpp
)

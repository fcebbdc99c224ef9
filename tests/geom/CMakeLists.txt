target_sources(boundlod_tests PRIVATE
  predicates_test.cpp
  lp_test.cpp
  minimax_test.cpp
)

target_sources(boundlod_tests PRIVATE
  ply_test.cpp
)

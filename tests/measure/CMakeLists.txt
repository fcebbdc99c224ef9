target_sources(boundlod_tests PRIVATE
  cli_test.cpp
  closest_point_test.cpp
  hausdorff_test.cpp
)

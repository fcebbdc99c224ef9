target_sources(boundlod_tests PRIVATE
  closest_point_test.cpp
  hausdorff_test.cpp
)

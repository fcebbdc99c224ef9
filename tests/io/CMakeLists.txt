target_sources(boundlod_tests PRIVATE
  ply_test.cpp
  obj_test.cpp
  off_stl_test.cpp
)

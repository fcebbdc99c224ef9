target_sources(boundlod_tests PRIVATE
  certify_test.cpp
  cover_test.cpp
  hinge_test.cpp
  cli_test.cpp
  levels_test.cpp
  support_test.cpp
)

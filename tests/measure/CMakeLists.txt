target_sources(boundlod_tests PRIVATE
  cli_test.cpp
  closest_point_test.cpp
  hausdorff_test.cpp
  bound_text_test.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/bound_text.cpp  # the CLI's one pure helper, tested on its own
)

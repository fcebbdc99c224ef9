target_sources(boundlod_tests PRIVATE
  stream_test.cpp
  chunk_test.cpp
  stream_info_test.cpp
  pipeline_test.cpp
  chunked_cli_test.cpp
)

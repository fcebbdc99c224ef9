# chunk/: a mesh file cut into spatial chunks on disk, and statistics of a file in one streaming pass.
target_sources(boundlod PRIVATE
  chunk_file.cpp
  chunk_task.cpp
  pipeline.cpp
  chunker.cpp
  stream_stats.cpp
)

# mesh/: the triangle mesh, connectivity for collapses, classification, generators.
target_sources(boundlod PRIVATE
  generate.cpp
  topology_stats.cpp
)

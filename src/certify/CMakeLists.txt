# certify/: a certified interval of the Hausdorff distance between two triangle soups
# (include/boundlod/certify.h, docs/certify.md). Its own BVH and point–triangle bounds: code apart
# from the simplifier and from the measure/ referee. Uses mesh.h and mesh/float32.h only.
target_sources(boundlod PRIVATE
  branch_bound.cpp
  cover.cpp
  hinge.cpp
  certify.cpp
  memory.cpp
  plane.cpp
  point_triangle.cpp
  triangle_tree.cpp
)

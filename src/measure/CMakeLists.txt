# measure/: the independent referee — surface sampling, a BVH with exact closest points, and the
# sampled Hausdorff distance (include/boundlod/measure.h). Uses mesh.h only, no simplifier code.
target_sources(boundlod PRIVATE
  bvh.cpp
  closest_point.cpp
  hausdorff.cpp
  sampling.cpp
)

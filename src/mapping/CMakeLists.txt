# mapping/: one collapse's local mapping (paper §4–5): projection, placement, one-to-one test,
# overlay cell vertices, height, box propagation.
target_sources(boundlod PRIVATE
  deviation.cpp
  evaluate.cpp
  neighborhood.cpp
  one_to_one.cpp
  overlay.cpp
  placement.cpp
  projection.cpp
  seams.cpp
  texture.cpp
)

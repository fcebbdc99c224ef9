# geom/: vectors, boxes, tolerances, filtered predicates, small LPs. Knows about nothing else.
target_sources(boundlod PRIVATE
  predicates.cpp
  lp.cpp
)

# mapping/: see docs/design.md
target_sources(boundlod PRIVATE)

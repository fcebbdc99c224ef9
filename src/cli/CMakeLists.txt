target_sources(boundlod_cli PRIVATE
  main.cpp
  cmd_demo.cpp
  cmd_simplify.cpp
  cmd_info.cpp
  cmd_measure.cpp
)

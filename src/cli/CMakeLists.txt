target_sources(boundlod_cli PRIVATE
  main.cpp
  cmd_demo.cpp
)

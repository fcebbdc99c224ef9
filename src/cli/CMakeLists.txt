target_sources(boundlod_cli PRIVATE
  main.cpp
  cmd_demo.cpp
  error_option.cpp
  cmd_simplify.cpp
  cmd_info.cpp
  cmd_measure.cpp
  cmd_lod.cpp
  cmd_pm.cpp
  cmd_extract.cpp
  progress.cpp
  threads.cpp
)

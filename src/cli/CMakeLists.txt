target_sources(boundlod_cli PRIVATE
  main.cpp
  cmd_demo.cpp
  error_option.cpp
  cmd_simplify.cpp
  chunked_simplify.cpp
  attribute_options.cpp
  simplify_report.cpp
  cmd_info.cpp
  cmd_measure.cpp
  cmd_certify.cpp
  cmd_lod.cpp
  cmd_pm.cpp
  cmd_extract.cpp
  cmd_view.cpp
  surface_input.cpp
  bound_text.cpp
  static_server.cpp
  progress.cpp
  threads.cpp
  output_paths.cpp
  number_options.cpp
  order_option.cpp
)
# `boundlod view` serves web/ (viewer/ and node_modules/); this is where it looks last
# (cmd_view.cpp: after $BOUNDLOD_WEB_DIR and the directory beside the executable).
find_package(Threads REQUIRED)
target_link_libraries(boundlod_cli PRIVATE Threads::Threads)
target_compile_definitions(boundlod_cli PRIVATE BOUNDLOD_SOURCE_WEB_DIR="${PROJECT_SOURCE_DIR}/web")

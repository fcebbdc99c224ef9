# io/: readers and writers behind read_scene / write_scene (include/boundlod/io.h).
target_sources(boundlod PRIVATE
  io.cpp
  ply_header.cpp
  read_ply.cpp
  read_off.cpp
  read_stl.cpp
  read_obj.cpp
  read_gltf.cpp
  write_obj.cpp
  write_ply.cpp
  blpm.cpp
  pm_level.cpp
  temp_output.cpp
  mapped_file.cpp
  stream_mesh.cpp
)

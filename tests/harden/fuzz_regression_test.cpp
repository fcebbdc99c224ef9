// Minimal reproductions of what the fuzzers found (fuzz/, docs/hardening.md "Findings").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "boundlod/error.h"
#include "boundlod/io.h"
#include "support/models.h"

namespace boundlod {
namespace {

std::string read_error(const std::string& name, const std::string& bytes) {
  const auto path = test::temp_dir() / name;
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    read_scene(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " did not throw InputError";
  return {};
}

// fuzz_obj, heap-buffer-overflow in read_obj.cpp compact(): tinyobjloader reads the corner "1/"
// as vertex 1 with the *next* corner's number as its texture coordinate, an index the pre-scan
// never saw (there is no vt at all), and the attribute compaction wrote past its array.
TEST(FuzzRegression, ObjCornerWithTrailingSlashIsRefused) {
  const std::string e = read_error("trailing_slash.obj", "v 1 0 0\nv 0 1 4\nv 1 1 0\nf 1/ 3 3\n");
  EXPECT_NE(e.find("line 4"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed face corner '1/'"), std::string::npos) << e;
  // With texture coordinates present the same misreading is silent: refused as well.
  read_error("trailing_slash_vt.obj", "v 1 0 0\nv 0 1 4\nv 1 1 0\nvt 0 0\nvt 1 1\nf 1/ 2 3\n");
}

// fuzz_ply, UBSan "3.22222e+113 is outside the range of representable values of type 'unsigned
// long'" in read_ply.cpp read_list_count: an ascii list length is parsed as a double and was cast
// to uint64 unchecked. The same cast was in the message for an out-of-range vertex index.
TEST(FuzzRegression, PlyAsciiListLengthOutOfRangeIsRefused) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  std::string e = read_error("list_length.ply", header + "3.2e113 0 1 2\n");
  EXPECT_NE(e.find("bad list length 3.1999999999999998e+113"), std::string::npos) << e;
  e = read_error("list_length_2pow64.ply", header + "18446744073709551616 0 1 2\n");
  EXPECT_NE(e.find("bad list length"), std::string::npos) << e;
  e = read_error("index_huge.ply", header + "3 0 1 1e300\n");
  EXPECT_NE(e.find("vertex index 1.0000000000000001e+300 out of range (3 vertices)"), std::string::npos) << e;
  e = read_error("index_integer.ply", header + "3 0 1 7\n");  // integral values print as integers
  EXPECT_NE(e.find("vertex index 7 out of range (3 vertices)"), std::string::npos) << e;
  e = read_error("index_nan.ply", header + "3 0 1 nan\n");
  EXPECT_NE(e.find("vertex index nan out of range"), std::string::npos) << e;
}

}  // namespace
}  // namespace boundlod

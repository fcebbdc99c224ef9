// Every prefix of a valid file either reads or throws InputError — never crashes or reads out of
// bounds (run under the asan preset to check the latter).
#include <gtest/gtest.h>

#include "boundlod/generate.h"
#include "io_test_util.h"

namespace boundlod::test {
namespace {

// At least `min_errors_per_byte` of the prefixes must be rejected (OBJ prefixes are often valid).
void expect_every_prefix_is_safe(const std::filesystem::path& valid, const std::string& ext,
                                 double min_errors_per_byte = 0.5) {
  std::ifstream in(valid, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto dir = temp_dir();
  size_t errors = 0;
  for (size_t n = 0; n < bytes.size(); ++n) {
    const auto path = write_file(dir, "cut" + ext, bytes.substr(0, n));
    try {
      read_scene(path);
    } catch (const InputError& e) {
      ++errors;
      EXPECT_CONTAINS(std::string(e.what()), "cut" + ext);
    }
  }
  EXPECT_GE(static_cast<double>(errors), min_errors_per_byte * static_cast<double>(bytes.size()));
}

Scene small_scene() {
  Scene s;
  s.parts.push_back(Part{});
  s.parts[0].name = "grid";
  s.parts[0].mesh = make_grid(2);
  return s;
}

TEST(Truncation, EveryPrefixOfABinaryPlyIsSafe) {
  const auto path = temp_dir() / "valid.ply";
  write_scene(path, small_scene());
  expect_every_prefix_is_safe(path, ".ply");
}

TEST(Truncation, EveryPrefixOfAnObjIsSafe) {
  const auto path = temp_dir() / "valid.obj";
  write_scene(path, small_scene());
  expect_every_prefix_is_safe(path, ".obj", 0.1);
}

TEST(Truncation, EveryPrefixOfABinaryStlIsSafe) {
  std::string s(80, ' ');
  put<uint32_t>(s, 2);
  for (int t = 0; t < 2; ++t) {
    for (int k = 0; k < 12; ++k) put<float>(s, static_cast<float>((k * 7 + t) % 3));
    put<uint16_t>(s, 0);
  }
  expect_every_prefix_is_safe(write_file(temp_dir(), "valid.stl", s), ".stl");
}

}  // namespace
}  // namespace boundlod::test

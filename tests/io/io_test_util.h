// Helpers for the io tests: files written from strings, binary packing, error capture.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "boundlod/error.h"
#include "boundlod/io.h"
#include "support/models.h"

namespace boundlod::test {

inline std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name,
                                        const std::string& bytes) {
  auto path = dir / name;
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// Appends `value` in little- or big-endian byte order.
template <class T>
void put(std::string& out, T value, bool big_endian = false) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big))
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(b, sizeof(T));
}

// The message of the InputError that reading `path` throws; fails the test when none is thrown.
inline std::string read_error(const std::filesystem::path& path, const ReadOptions& options = {}) {
  try {
    read_scene(path, options);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "reading " << path << " did not throw InputError";
  return {};
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

#define EXPECT_CONTAINS(s, part) EXPECT_TRUE(::boundlod::test::contains(s, part)) << "message: " << (s)

inline std::vector<Tri> tris(std::initializer_list<Tri> t) { return t; }

}  // namespace boundlod::test

// Helpers for the io tests: files written from strings, binary packing, error capture.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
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

// A .glb container (glTF §4.4): the header, the JSON chunk (padded with spaces to 4 bytes) and,
// when `bin` is not empty, a BIN chunk whose length field says `bin_length` (default: its size).
inline std::string glb_container(std::string json, const std::string& bin, uint32_t bin_length = UINT32_MAX) {
  while (json.size() % 4) json += ' ';
  std::string glb = "glTF";
  put<uint32_t>(glb, 2);
  put<uint32_t>(glb, static_cast<uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put<uint32_t>(glb, static_cast<uint32_t>(json.size()));
  glb += "JSON" + json;
  if (bin.empty()) return glb;
  put<uint32_t>(glb, bin_length == UINT32_MAX ? static_cast<uint32_t>(bin.size()) : bin_length);
  return glb + std::string("BIN\0", 4) + bin;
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

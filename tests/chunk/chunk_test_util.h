// Helpers for the chunk tests: a mesh written in every variant the streaming reader takes, and a
// sink that keeps what it is given.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "boundlod/generate.h"
#include "io/io_test_util.h"
#include "io/stream_mesh.h"

namespace boundlod::test {

enum class Variant { PlyAscii, PlyLittle, PlyBig, Obj };
inline const Variant kVariants[] = {Variant::PlyAscii, Variant::PlyLittle, Variant::PlyBig, Variant::Obj};
inline const char* variant_name(Variant v) {
  return v == Variant::PlyAscii    ? "ply-ascii"
         : v == Variant::PlyLittle ? "ply-le"
         : v == Variant::PlyBig    ? "ply-be"
                                   : "obj";
}

// Faces as written: triangles or polygons (fan-triangulated by the readers).
using Faces = std::vector<std::vector<uint32_t>>;

inline std::string g17(double d) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", d);
  return b;
}

// Positions as float64 (exact in every variant); an extra per-vertex property and an extra element
// that the readers skip; a uchar-count list of int indices.
inline std::string ply_bytes(const std::vector<Vec3>& p, const Faces& faces, Variant v) {
  const bool big = v == Variant::PlyBig;
  std::string s = std::string("ply\nformat ") +
                  (v == Variant::PlyAscii ? "ascii"
                   : big                  ? "binary_big_endian"
                                          : "binary_little_endian") +
                  " 1.0\ncomment written by the chunk tests\nelement vertex " + std::to_string(p.size()) +
                  "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar flags\n"
                  "element face " +
                  std::to_string(faces.size()) +
                  "\nproperty list uchar int vertex_indices\nelement extra 1\nproperty float w\nend_header\n";
  for (const Vec3& q : p) {
    if (v == Variant::PlyAscii) {
      s.append(g17(q.x)).append(" ").append(g17(q.y)).append(" ").append(g17(q.z)).append(" 7\n");
    } else {
      put<double>(s, q.x, big), put<double>(s, q.y, big), put<double>(s, q.z, big), put<uint8_t>(s, 7, big);
    }
  }
  for (const auto& f : faces) {
    if (v == Variant::PlyAscii) {
      s += std::to_string(f.size());
      for (uint32_t i : f) s.append(" ").append(std::to_string(i));
      s += "\n";
    } else {
      put<uint8_t>(s, static_cast<uint8_t>(f.size()), big);
      for (uint32_t i : f) put<int32_t>(s, static_cast<int32_t>(i), big);
    }
  }
  if (v == Variant::PlyAscii)
    s += "0.5\n";
  else
    put<float>(s, 0.5f, big);
  return s;
}

// Every third face written with negative (relative) indices, the rest 1-based.
inline std::string obj_bytes(const std::vector<Vec3>& p, const Faces& faces) {
  std::string s = "# written by the chunk tests\n";
  for (const Vec3& q : p)
    s.append("v ").append(g17(q.x)).append(" ").append(g17(q.y)).append(" ").append(g17(q.z)).append("\n");
  for (size_t k = 0; k < faces.size(); ++k) {
    s += "f";
    for (uint32_t i : faces[k])
      s.append(" ").append(k % 3 == 2 ? std::to_string(static_cast<long long>(i) - static_cast<long long>(p.size()))
                                      : std::to_string(i + 1));
    s += "\n";
  }
  return s;
}

inline std::filesystem::path write_variant(const std::filesystem::path& dir, const std::string& stem,
                                           const std::vector<Vec3>& p, const Faces& faces, Variant v) {
  if (v == Variant::Obj) return write_file(dir, stem + ".obj", obj_bytes(p, faces));
  return write_file(dir, stem + std::string("-") + variant_name(v) + ".ply", ply_bytes(p, faces, v));
}

inline Faces faces_of(const Mesh& m) {
  Faces f;
  for (const Tri& t : m.triangles) f.push_back({t[0], t[1], t[2]});
  return f;
}

// What the streaming reader hands on, kept.
struct CollectSink : detail::TriangleSink {
  std::vector<Vec3> positions;
  std::vector<Tri> received;  // the triangles
  int vertex_calls = 0;
  bool triangles_before_vertices = false;
  void vertices(std::vector<Vec3>&& p) override {
    positions = std::move(p);
    ++vertex_calls;
  }
  void triangles(std::span<const Tri> b) override {
    if (vertex_calls == 0) triangles_before_vertices = true;
    received.insert(received.end(), b.begin(), b.end());
  }
};

// A triangle as its three corner positions.
using Corners = std::array<double, 9>;
inline Corners corners(const std::vector<Vec3>& p, const Tri& t) {
  return {p[t[0]].x, p[t[0]].y, p[t[0]].z, p[t[1]].x, p[t[1]].y, p[t[1]].z, p[t[2]].x, p[t[2]].y, p[t[2]].z};
}
inline std::vector<Corners> corner_list(const std::vector<Vec3>& p, const std::vector<Tri>& tris) {
  std::vector<Corners> out;
  for (const Tri& t : tris) out.push_back(corners(p, t));
  return out;
}

}  // namespace boundlod::test

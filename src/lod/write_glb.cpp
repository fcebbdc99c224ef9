// GLB writer for LOD chains (docs/lod.md): MSFT_lod on each part's finest node, the lower levels
// as nodes outside the scene, per-level extras with the guaranteed bound and switching distance.
//
// Per level: corners become vertices keyed by (position, uv) so UV seams split vertices and
// nothing else does; normals are area-weighted per position (smooth across UV seams); the index
// buffer is reordered for the vertex cache, then the vertices for fetch locality (meshoptimizer).
#include <meshoptimizer.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "boundlod/error.h"
#include "boundlod/lod.h"
#include "io/batch_write.h"
#include "io/readers.h"
#include "io/utf8.h"
#include "io/write_common.h"
#include "lod/write_glb.h"

namespace boundlod {
namespace {

using tinygltf::Value;

struct Vertices {
  std::vector<float> positions;  // xyz
  std::vector<float> normals;    // xyz, unit
  std::vector<float> uvs;        // st (glTF's t runs down: t = 1 − v)
  std::vector<uint32_t> indices;
  size_t count() const { return positions.size() / 3; }
};

Vertices build_vertices(const Mesh& m, double& max_rounding) {
  const bool uv = m.has_uvs();
  // Area-weighted normals per position: cross products are twice the area times the unit normal.
  std::vector<Vec3> normal(m.positions.size());
  for (const Tri& t : m.triangles) {
    const Vec3 n = cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    for (uint32_t v : t) normal[v] = normal[v] + n;
  }
  Vertices out;
  // One glTF vertex per distinct (position, UV, normal) corner: seams split, positions shared.
  std::map<std::array<uint32_t, 3>, uint32_t> ids;
  const bool corner_normals = m.has_normals();
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const uint32_t p = m.triangles[t][static_cast<size_t>(k)];
      const uint32_t u = uv ? m.uv_triangles[t][static_cast<size_t>(k)] : 0;
      const uint32_t nn = corner_normals ? m.normal_triangles[t][static_cast<size_t>(k)] : 0;
      auto [it, fresh] = ids.try_emplace({p, u, nn}, static_cast<uint32_t>(out.count()));
      if (fresh) {
        const detail::FloatPoint f = detail::round_to_float(m.positions[p], max_rounding);
        out.positions.insert(out.positions.end(), {f.x, f.y, f.z});
        const Vec3 raw = corner_normals ? m.normals[nn] : normal[p];
        const double len = length(raw);
        // A vertex whose triangles all have zero area has no direction; any unit vector is valid.
        const Vec3 n = len > 0 ? (1 / len) * raw : Vec3{0, 0, 1};
        out.normals.insert(out.normals.end(),
                           {static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z)});
        if (uv) {
          const Vec2 st = m.uvs[u];
          out.uvs.insert(out.uvs.end(), {static_cast<float>(st.x), static_cast<float>(1 - st.y)});
        }
      }
      out.indices.push_back(it->second);
    }
  // Vertex cache order (Forsyth-style, meshoptimizer), then vertices in first-use order.
  const size_t n = out.count();
  std::vector<uint32_t> optimized(out.indices.size());
  meshopt_optimizeVertexCache(optimized.data(), out.indices.data(), out.indices.size(), n);
  std::vector<uint32_t> remap(n);
  meshopt_optimizeVertexFetchRemap(remap.data(), optimized.data(), optimized.size(), n);
  meshopt_remapIndexBuffer(out.indices.data(), optimized.data(), optimized.size(), remap.data());
  auto remap_stream = [&](std::vector<float>& s, size_t width) {
    if (s.empty()) return;
    std::vector<float> r(s.size());
    meshopt_remapVertexBuffer(r.data(), s.data(), n, width * sizeof(float), remap.data());
    s = std::move(r);
  };
  remap_stream(out.positions, 3);
  remap_stream(out.normals, 3);
  remap_stream(out.uvs, 2);
  return out;
}

class GlbBuilder {
 public:
  GlbBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "boundlod 0.1.0";
    model_.buffers.emplace_back();
  }

  // Appends raw bytes as a buffer view (4-byte aligned, as float accessors require).
  int view(const void* data, size_t bytes, int target) {
    auto& buf = model_.buffers[0].data;
    while (buf.size() % 4) buf.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    model_.bufferViews.push_back(v);
    return static_cast<int>(model_.bufferViews.size() - 1);
  }

  int accessor(int view_index, int component, size_t count, int type, std::vector<double> min = {},
               std::vector<double> max = {}) {
    tinygltf::Accessor a;
    a.bufferView = view_index;
    a.componentType = component;
    a.count = count;
    a.type = type;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  int mesh(const std::string& name, const Vertices& v, int material, Value extras) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = material;
    std::vector<double> lo(3, 0), hi(3, 0);
    for (size_t i = 0; i < v.count(); ++i)
      for (size_t a = 0; a < 3; ++a) {
        const double x = v.positions[3 * i + a];
        lo[a] = i == 0 ? x : std::min(lo[a], x);
        hi[a] = i == 0 ? x : std::max(hi[a], x);
      }
    prim.attributes["POSITION"] =
        accessor(view(v.positions.data(), v.positions.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                 TINYGLTF_COMPONENT_TYPE_FLOAT, v.count(), TINYGLTF_TYPE_VEC3, lo, hi);
    prim.attributes["NORMAL"] = accessor(view(v.normals.data(), v.normals.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                                         TINYGLTF_COMPONENT_TYPE_FLOAT, v.count(), TINYGLTF_TYPE_VEC3);
    if (!v.uvs.empty())
      prim.attributes["TEXCOORD_0"] = accessor(view(v.uvs.data(), v.uvs.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                                               TINYGLTF_COMPONENT_TYPE_FLOAT, v.count(), TINYGLTF_TYPE_VEC2);
    if (v.count() <= 0xffff) {  // 16-bit indices when they fit: half the index memory
      std::vector<uint16_t> small(v.indices.begin(), v.indices.end());
      prim.indices = accessor(view(small.data(), small.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, small.size(), TINYGLTF_TYPE_SCALAR);
    } else {
      prim.indices = accessor(view(v.indices.data(), v.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, v.indices.size(), TINYGLTF_TYPE_SCALAR);
    }
    tinygltf::Mesh m;
    m.name = detail::valid_utf8(name);
    m.primitives.push_back(prim);
    m.extras = std::move(extras);
    model_.meshes.push_back(m);
    return static_cast<int>(model_.meshes.size() - 1);
  }

  // Material `name` (textured when `with_texture` and the material has a readable texture).
  int material(const LodScene& scene, const std::string& name, bool with_texture) {
    const auto key = std::make_pair(name, with_texture);
    if (auto it = materials_.find(key); it != materials_.end()) return it->second;
    const Material* src = nullptr;
    for (const Material& m : scene.materials)
      if (m.name == name) src = &m;
    tinygltf::Material out;
    out.name = name.empty() ? "boundlod_default" : detail::valid_utf8(name);
    // Matte dielectric: the glTF default (metallic 1) renders near-black without an environment.
    out.pbrMetallicRoughness.metallicFactor = 0;
    out.pbrMetallicRoughness.roughnessFactor = 0.8;
    out.doubleSided = false;
    if (src) {
      out.pbrMetallicRoughness.baseColorFactor.assign(src->base_color.begin(), src->base_color.end());
      if (src->base_color[3] < 1) out.alphaMode = "BLEND";
      if (with_texture && !src->base_color_texture.empty()) {
        const int tex = texture(scene, src->base_color_texture);
        if (tex >= 0) out.pbrMetallicRoughness.baseColorTexture.index = tex;
      }
    } else {
      out.pbrMetallicRoughness.baseColorFactor = {0.8, 0.8, 0.8, 1};
    }
    if (!with_texture) out.name += "_untextured";
    model_.materials.push_back(out);
    const int index = static_cast<int>(model_.materials.size() - 1);
    materials_[key] = index;
    return index;
  }

  tinygltf::Model& model() { return model_; }

 private:
  // Embeds a PNG or JPEG in the binary chunk; −1 (and a warning) when it cannot be read.
  int texture(const LodScene& scene, const std::string& path_text) {
    if (auto it = textures_.find(path_text); it != textures_.end()) return it->second;
    std::filesystem::path path(path_text);
    if (path.is_relative()) path = scene.texture_dir / path;
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    const char* mime = ext == ".png" ? "image/png" : (ext == ".jpg" || ext == ".jpeg") ? "image/jpeg" : nullptr;
    // Read like any input (load_source: a regular file within the size limit), so a texture path
    // naming a FIFO or a device cannot hang the writer or fill the memory.
    std::string bytes, why_not;
    if (mime) {
      try {
        bytes = detail::load_source(path).bytes;
      } catch (const InputError& e) {
        why_not = e.reason();
      }
    }
    int index = -1;
    if (!mime) {
      std::fprintf(stderr, "warning: %s: texture not embedded (only PNG and JPEG go into a GLB)\n",
                   path.string().c_str());
    } else if (bytes.empty()) {
      std::fprintf(stderr, "warning: %s: texture not embedded (%s)\n", path.string().c_str(), why_not.c_str());
    } else {
      tinygltf::Image image;
      image.name = detail::valid_utf8(path.stem().string());
      image.mimeType = mime;
      image.bufferView = view(bytes.data(), bytes.size(), 0);
      model_.images.push_back(image);
      tinygltf::Texture tex;
      tex.source = static_cast<int>(model_.images.size() - 1);
      model_.textures.push_back(tex);
      index = static_cast<int>(model_.textures.size() - 1);
    }
    textures_[path_text] = index;
    return index;
  }

  tinygltf::Model model_;
  std::map<std::pair<std::string, bool>, int> materials_;
  std::map<std::string, int> textures_;
};

Value number(double v) { return Value(v); }
Value integer(uint64_t v) { return Value(static_cast<double>(v)); }

// A level's figures in scene units. The chain is built in the part's coordinates; the node matrix
// moves the level's float32 positions into the scene, where a distance grows by at most the
// stretch. The bound already holds the rounding of those positions, so stretching it covers the
// file. The part's sphere grows the same way (radius × stretch about the moved centre), which
// gives the switching distance and the coverage for the scene.
struct SceneLevel {
  double bound, switch_distance, screen_coverage;
  double mapping_bound, certified_bound;  // the two proofs bound is the smaller of (certified: +inf if none)
};

SceneLevel in_scene(const LodChain& chain, const LodLevel& level, double stretch) {
  const double mapping = stretched(stretch, level.mapping_bound), certified = stretched(stretch, level.certified_bound);
  if (stretch == 1) return {level.bound, level.switch_distance, level.screen_coverage, mapping, certified};
  const double bound = stretched(stretch, level.bound);
  if (level.index == 0) return {bound, 0, level.screen_coverage, mapping, certified};  // used from distance 0
  const double radius = stretched(stretch, chain.sphere.radius);
  const double distance = switch_distance(bound, radius, chain.view);
  return {bound, distance, screen_coverage(distance, radius, chain.view), mapping, certified};
}

// What a viewer needs to choose its own switching policy. bound, switch_distance and
// screen_coverage are in scene units; the sphere is in the node's own coordinates (a viewer
// moves it with the node's matrix), and bound_relative is relative to the part's own diagonal.
Value level_extras(const LodChain& chain, const LodLevel& level, const SceneLevel& scene) {
  Value::Object o;
  o["boundlod_level"] = Value(static_cast<int>(level.index));
  o["triangles"] = integer(level.triangles);
  o["scene_level"] = integer(level.scene_level);
  if (level.vanished) o["vanished"] = Value(true);
  o["bound"] = number(scene.bound);
  o["bound_relative"] = number(level.bound_relative);
  o["mapping_bound"] = number(scene.mapping_bound);
  if (std::isfinite(scene.certified_bound)) o["certified_bound"] = number(scene.certified_bound);
  o["switch_distance"] = number(scene.switch_distance);
  if (std::isfinite(scene.screen_coverage)) o["screen_coverage"] = number(scene.screen_coverage);
  o["pixels"] = number(chain.view.pixels);
  o["fov_degrees"] = number(chain.view.fov_degrees);
  o["height_pixels"] = number(chain.view.height_pixels);
  o["sphere_center"] =
      Value(Value::Array{number(chain.sphere.center.x), number(chain.sphere.center.y), number(chain.sphere.center.z)});
  o["sphere_radius"] = number(chain.sphere.radius);
  return Value(std::move(o));
}

}  // namespace

namespace detail {

WriteReport write_lod_glb_to(OutputBatch& batch, const std::filesystem::path& file, const LodScene& scene) {
  GlbBuilder b;
  WriteReport report;
  tinygltf::Scene root;
  root.name = "boundlod";
  for (const LodPart& part : scene.parts) {
    const LodChain& chain = part.chain;
    // glTF accessors need at least one element: a part without triangles is left out.
    if (chain.levels.empty() || chain.levels[0].triangles == 0) continue;
    std::vector<int> nodes;
    const double stretch = transform_stretch(part.transform);
    std::vector<SceneLevel> scene_levels;
    for (const LodLevel& level : chain.levels) {
      scene_levels.push_back(in_scene(chain, level, stretch));
      const std::string name = (part.name.empty() ? "part" : part.name) + "_lod" + std::to_string(level.index);
      tinygltf::Node node;
      node.name = detail::valid_utf8(name);
      // A vanished part's level is a node without a mesh (glTF allows it; MSFT_lod then draws
      // nothing for the part): accessors need at least one element.
      if (!level.vanished) {
        Vertices v;
        try {
          v = build_vertices(level.mesh, report.max_rounding);
        } catch (const std::range_error& e) {  // nothing is written yet: the file is built in memory
          throw InputError(file.string(), name, e.what());
        }
        const int material = b.material(scene, part.material, level.mesh.has_uvs());
        node.mesh = b.mesh(name, v, material, level_extras(chain, level, scene_levels.back()));
      }
      node.extras = level_extras(chain, level, scene_levels.back());
      if (!detail::is_identity(part.transform)) node.matrix.assign(part.transform.begin(), part.transform.end());
      b.model().nodes.push_back(node);
      nodes.push_back(static_cast<int>(b.model().nodes.size() - 1));
    }
    tinygltf::Node& top = b.model().nodes[static_cast<size_t>(nodes[0])];
    if (nodes.size() > 1) {
      Value::Array ids, coverage;
      for (size_t i = 1; i < nodes.size(); ++i) ids.push_back(Value(nodes[i]));
      // MSFT_lod: one value per level; level i is drawn while coverage ≥ value i (and below value
      // i − 1). Value i is where level i + 1 takes over; the last is 0, so the coarsest level is
      // never culled.
      for (size_t i = 1; i < chain.levels.size(); ++i) coverage.push_back(number(scene_levels[i].screen_coverage));
      coverage.push_back(number(0));
      Value::Object lod;
      lod["ids"] = Value(std::move(ids));
      top.extensions["MSFT_lod"] = Value(std::move(lod));
      Value::Object extras = top.extras.Get<Value::Object>();
      extras["MSFT_screencoverage"] = Value(std::move(coverage));
      top.extras = Value(std::move(extras));
    }
    root.nodes.push_back(nodes[0]);  // lower levels stay out of the scene, as MSFT_lod requires
  }
  tinygltf::Model& model = b.model();
  bool any_lod = false;
  for (const tinygltf::Node& n : model.nodes) any_lod = any_lod || n.extensions.count("MSFT_lod");
  if (any_lod) model.extensionsUsed.push_back("MSFT_lod");
  model.scenes.push_back(root);
  model.defaultScene = 0;
  if (model.buffers[0].data.empty())
    model.buffers.clear();
  else
    while (model.buffers[0].data.size() % 4) model.buffers[0].data.push_back(0);

  tinygltf::TinyGLTF writer;
  writer.SetImageWriter(nullptr, nullptr);  // images are already in buffer views
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    throw InputError(file.string(), "", "tinygltf could not serialise the model");
  write_bytes_to(batch, file, out.str());
  return report;
}

std::vector<std::filesystem::path> write_lod_levels_to(OutputBatch& batch, const std::filesystem::path& file,
                                                       const LodScene& scene) {
  const size_t levels = scene_level_count(scene);
  std::vector<std::filesystem::path> written;
  for (size_t k = 0; k < levels; ++k) {
    Scene out;
    out.materials = scene.materials;
    for (const LodPart& p : scene.parts) {
      if (p.chain.levels.empty()) continue;
      Part part;
      part.name = p.name;
      part.material = p.material;
      part.transform = p.transform;
      // The part's level serving scene level k; a part that has vanished is not in the file.
      const LodLevel& level = p.chain.levels[level_serving(p.chain, k)];
      if (level.vanished) continue;
      part.mesh = level.mesh;
      out.parts.push_back(std::move(part));
    }
    const std::filesystem::path path = lod_level_path(file, k);
    write_scene_to(batch, path, out);
    written.push_back(path);
  }
  return written;
}

}  // namespace detail

size_t scene_level_count(const LodScene& scene) {
  size_t levels = 0;
  for (const LodPart& p : scene.parts)
    if (!p.chain.levels.empty()) levels = std::max<size_t>(levels, p.chain.levels.back().scene_level + 1);
  return levels;
}

std::filesystem::path lod_level_path(const std::filesystem::path& file, size_t k) {
  std::filesystem::path path = file;
  return path.replace_filename(file.stem().string() + "_lod" + std::to_string(k) + file.extension().string());
}

WriteReport write_lod_glb(OutputBatch& batch, const std::filesystem::path& file, const LodScene& scene) {
  return detail::write_lod_glb_to(batch.impl(), file, scene);
}

std::vector<std::filesystem::path> write_lod_levels(OutputBatch& batch, const std::filesystem::path& file,
                                                    const LodScene& scene) {
  return detail::write_lod_levels_to(batch.impl(), file, scene);
}

WriteReport write_lod_glb(const std::filesystem::path& file, const LodScene& scene) {
  detail::OutputBatch batch;
  const WriteReport report = detail::write_lod_glb_to(batch, file, scene);
  batch.commit();
  return report;
}

// Every level is complete before any is renamed: a failure (disk full at level 3) leaves the old
// levels, never a mix of old and new ones.
std::vector<std::filesystem::path> write_lod_levels(const std::filesystem::path& file, const LodScene& scene) {
  detail::OutputBatch batch;
  std::vector<std::filesystem::path> written = detail::write_lod_levels_to(batch, file, scene);
  batch.commit();
  return written;
}

}  // namespace boundlod

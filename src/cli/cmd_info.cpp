// `boundlod info FILE [--json]`: topology statistics per part and for the whole scene.
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "boundlod/io.h"
#include "boundlod/stats.h"
#include "chunk/stream_stats.h"
#include "cli/commands.h"
#include "cli/json_text.h"

namespace boundlod::cli {
namespace {

nlohmann::ordered_json to_json(const PreparationStats& p) {
  return {{"welded_vertices", p.welded_vertices},
          {"dropped_degenerate", p.dropped_degenerate},
          {"dropped_duplicate", p.dropped_duplicate},
          {"flipped_triangles", p.flipped_triangles},
          {"cut_edges", p.cut_edges},
          {"split_vertices", p.split_vertices},
          {"locked_vertices", p.locked_vertices}};
}

nlohmann::ordered_json to_json(const MeshStats& s) {
  auto vec = [](Vec3 v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); };
  return {
      {"vertices", s.vertices},
      {"listed_vertices", s.listed_vertices},
      {"triangles", s.triangles},
      {"edges", s.edges},
      {"border_edges", s.border_edges},
      {"border_loops", s.border_loops},
      {"nonmanifold_edges", s.nonmanifold_edges},
      {"nonmanifold_vertices", s.nonmanifold_vertices},
      {"orientation_flips", s.orientation_flips},
      {"orientable", s.orientable},
      {"components", s.components},
      {"euler_characteristic", s.euler_characteristic},
      {"genus", s.genus},  // −1: undefined (non-manifold or non-orientable component)
      {"degenerate_triangles", s.degenerate_triangles},
      {"duplicate_triangles", s.duplicate_triangles},
      {"bbox_min", vec(s.bbox_min)},
      {"bbox_max", vec(s.bbox_max)},
      {"bbox_diagonal", s.bbox_diagonal},
      {"has_uvs", s.has_uvs},
      {"has_normals", s.has_normals},
      {"has_colors", s.has_colors},
  };
}

// One row per figure, one column per part (plus the total when there are several parts).
void print_table(const Scene& scene, const SceneStats& stats) {
  std::vector<std::string> headers;
  std::vector<const MeshStats*> columns;
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    headers.push_back(scene.parts[i].name.empty() ? fmt::format("part {}", i) : scene.parts[i].name);
    columns.push_back(&stats.parts[i]);
  }
  if (columns.size() != 1) {
    headers.push_back("total");
    columns.push_back(&stats.total);
  }
  using Field = std::string (*)(const MeshStats&);
  const std::vector<std::pair<const char*, Field>> rows = {
      {"vertices (used)", [](const MeshStats& s) { return fmt::format("{}", s.vertices); }},
      {"vertices (listed)", [](const MeshStats& s) { return fmt::format("{}", s.listed_vertices); }},
      {"triangles", [](const MeshStats& s) { return fmt::format("{}", s.triangles); }},
      {"edges", [](const MeshStats& s) { return fmt::format("{}", s.edges); }},
      {"border edges", [](const MeshStats& s) { return fmt::format("{}", s.border_edges); }},
      {"border loops", [](const MeshStats& s) { return fmt::format("{}", s.border_loops); }},
      {"non-manifold edges", [](const MeshStats& s) { return fmt::format("{}", s.nonmanifold_edges); }},
      {"non-manifold vertices", [](const MeshStats& s) { return fmt::format("{}", s.nonmanifold_vertices); }},
      {"orientation flips", [](const MeshStats& s) { return fmt::format("{}", s.orientation_flips); }},
      {"orientable", [](const MeshStats& s) { return std::string(s.orientable ? "yes" : "no"); }},
      {"components", [](const MeshStats& s) { return fmt::format("{}", s.components); }},
      {"euler characteristic", [](const MeshStats& s) { return fmt::format("{}", s.euler_characteristic); }},
      {"genus", [](const MeshStats& s) { return s.genus < 0 ? std::string("undefined") : fmt::format("{}", s.genus); }},
      {"degenerate triangles", [](const MeshStats& s) { return fmt::format("{}", s.degenerate_triangles); }},
      {"duplicate triangles", [](const MeshStats& s) { return fmt::format("{}", s.duplicate_triangles); }},
      {"bbox min",
       [](const MeshStats& s) {
         return fmt::format("{:.6g} {:.6g} {:.6g}", s.bbox_min.x, s.bbox_min.y, s.bbox_min.z);
       }},
      {"bbox max",
       [](const MeshStats& s) {
         return fmt::format("{:.6g} {:.6g} {:.6g}", s.bbox_max.x, s.bbox_max.y, s.bbox_max.z);
       }},
      {"bbox diagonal", [](const MeshStats& s) { return fmt::format("{:.6g}", s.bbox_diagonal); }},
      {"uvs / normals / colors",
       [](const MeshStats& s) {
         return fmt::format("{} / {} / {}", s.has_uvs ? "yes" : "no", s.has_normals ? "yes" : "no",
                            s.has_colors ? "yes" : "no");
       }},
  };
  std::size_t label_width = 0;
  for (const auto& row : rows) label_width = std::max(label_width, std::string(row.first).size());
  std::vector<std::size_t> widths(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    widths[c] = headers[c].size();
    for (const auto& row : rows) widths[c] = std::max(widths[c], row.second(*columns[c]).size());
  }
  fmt::print("{:<{}}", "", label_width);
  for (std::size_t c = 0; c < columns.size(); ++c) fmt::print("  {:>{}}", headers[c], widths[c]);
  fmt::print("\n");
  for (const auto& row : rows) {
    fmt::print("{:<{}}", row.first, label_width);
    for (std::size_t c = 0; c < columns.size(); ++c) fmt::print("  {:>{}}", row.second(*columns[c]), widths[c]);
    fmt::print("\n");
  }
}

// A glTF chain of `boundlod lod` (MSFT_lod): per level, the triangles, the parts and the components
// kept (issue 26: components and whole parts may vanish within the bound; a vanished part's level
// has no mesh). Empty for any other file.
struct LevelComponents {
  uint32_t level = 0;
  std::size_t triangles = 0, parts = 0, components = 0;
};
std::vector<LevelComponents> lod_levels(const std::string& file) {
  std::vector<LevelComponents> out;
  const std::string ext = std::filesystem::path(file).extension().string();
  if (ext != ".glb" && ext != ".gltf" && ext != ".GLB" && ext != ".GLTF") return out;
  // Levels strictly lose triangles along each chain: a level equal to the previous is past every end.
  for (uint32_t k = 0; k < 64; ++k) {
    const SceneStats s =
        compute_stats(read_scene(file, {.apply_transforms = true, .weld = true, .warnings = nullptr, .lod_level = k}));
    if (k > 0 && s.total.triangles == out.back().triangles) break;
    std::size_t parts = 0;
    for (const MeshStats& part : s.parts) parts += part.triangles > 0;
    out.push_back({.level = k, .triangles = s.total.triangles, .parts = parts, .components = s.total.components});
  }
  if (out.size() < 2) out.clear();
  return out;
}

// Files over the in-memory reader's limit (io.cpp: 4 GiB) are streamed without being asked.
constexpr std::uintmax_t kStreamAbove = std::uintmax_t{4} << 30;

bool should_stream(const std::string& file, bool asked) {
  if (asked) return true;
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  std::error_code ec;
  return (ext == ".ply" || ext == ".obj") && std::filesystem::file_size(file, ec) > kStreamAbove && !ec;
}

// `info --stream`: the figures one pass gives in O(vertices) memory (chunk/stream_stats.h).
void print_streamed(const std::string& file, bool json) {
  const detail::StreamStats s = detail::stream_stats(file);
  auto vec = [](Vec3 v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); };
  if (json) {
    const nlohmann::ordered_json total{{"vertices", s.vertices},
                                       {"listed_vertices", s.listed_vertices},
                                       {"triangles", s.triangles},
                                       {"components", s.components},
                                       {"degenerate_triangles", s.degenerate_triangles},
                                       {"bbox_min", vec(s.bbox_min)},
                                       {"bbox_max", vec(s.bbox_max)},
                                       {"bbox_diagonal", s.bbox_diagonal},
                                       {"has_uvs", s.has_uvs},
                                       {"has_normals", s.has_normals},
                                       {"has_colors", s.has_colors}};
    fmt::print("{}\n", json_text(nlohmann::ordered_json{{"file", file}, {"streamed", true}, {"total", total}}));
    return;
  }
  fmt::print("{}: streamed in one pass (edge figures, genus and duplicates need the whole mesh: drop --stream)\n",
             file);
  fmt::print("vertices (used)        {}\nvertices (listed)      {}\ntriangles              {}\n", s.vertices,
             s.listed_vertices, s.triangles);
  fmt::print("components             {}\ndegenerate triangles   {}\n", s.components, s.degenerate_triangles);
  fmt::print("bbox min               {:.6g} {:.6g} {:.6g}\n", s.bbox_min.x, s.bbox_min.y, s.bbox_min.z);
  fmt::print("bbox max               {:.6g} {:.6g} {:.6g}\n", s.bbox_max.x, s.bbox_max.y, s.bbox_max.z);
  fmt::print("bbox diagonal          {:.6g}\n", s.bbox_diagonal);
  fmt::print("uvs / normals / colors {} / {} / {}\n", s.has_uvs ? "yes" : "no", s.has_normals ? "yes" : "no",
             s.has_colors ? "yes" : "no");
}

}  // namespace

void add_info_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("info", "Print topology statistics of a mesh file, per part and in total");
  static std::string file;
  static bool json = false, stream = false;
  cmd->add_option("FILE", file, "Mesh file (.obj .ply .off .stl .gltf .glb)")->required();
  cmd->add_flag("--json", json, "Print one JSON object {file, parts: [...], total: {...}}");
  cmd->add_flag("--stream", stream,
                "PLY / OBJ: one streaming pass in O(vertices) memory: counts, components, degenerate triangles, "
                "bbox (automatic above 4 GiB)");
  cmd->callback([&ctx] {
    if (should_stream(file, stream)) {
      print_streamed(file, json);
      ctx.exit_code = 0;
      return;
    }
    // Describe the file as it is: no welding, unreferenced vertices kept (listed_vertices).
    Scene scene = read_scene(file, {.apply_transforms = true, .weld = false});
    SceneStats stats = compute_stats(scene);
    // What simplification will do to each part first (§8 and mesh/split.h): weld exact
    // duplicates, drop degenerate and duplicate faces, orient, cut non-manifold junctions.
    std::vector<PreparationStats> prep;
    for (const Part& part : scene.parts) prep.push_back(preparation_stats(part.mesh));
    PreparationStats prep_total;
    for (const PreparationStats& p : prep) prep_total += p;
    if (json) {
      nlohmann::ordered_json out;
      out["file"] = file;
      out["parts"] = nlohmann::ordered_json::array();
      for (std::size_t i = 0; i < scene.parts.size(); ++i) {
        nlohmann::ordered_json part{{"name", scene.parts[i].name}, {"material", scene.parts[i].material}};
        part.update(to_json(stats.parts[i]));
        part["prepared"] = to_json(prep[i]);
        out["parts"].push_back(std::move(part));
      }
      out["total"] = to_json(stats.total);
      out["total"]["prepared"] = to_json(prep_total);
      const std::vector<LevelComponents> levels = lod_levels(file);
      if (!levels.empty()) {
        out["lod_levels"] = nlohmann::ordered_json::array();
        for (const LevelComponents& l : levels)
          out["lod_levels"].push_back(
              {{"level", l.level}, {"triangles", l.triangles}, {"parts", l.parts}, {"components", l.components}});
      }
      fmt::print("{}\n", json_text(out));
    } else {
      fmt::print("{}: {} part{}\n", file, scene.parts.size(), scene.parts.size() == 1 ? "" : "s");
      print_table(scene, stats);
      const PreparationStats& t = prep_total;
      fmt::print(
          "\nbefore simplifying: {} vertices welded, {} degenerate and {} duplicate triangles dropped,\n"
          "{} triangles re-oriented, {} non-manifold or inconsistent edges cut, {} vertices split\n"
          "({} junction vertices locked so the pieces stay joined)\n",
          t.welded_vertices, t.dropped_degenerate, t.dropped_duplicate, t.flipped_triangles, t.cut_edges,
          t.split_vertices, t.locked_vertices);
      const std::vector<LevelComponents> levels = lod_levels(file);
      if (!levels.empty()) fmt::print("\nMSFT_lod levels (welded):\n");
      for (const LevelComponents& l : levels)
        fmt::print("  level {}: {} triangles, {} parts and {} components kept\n", l.level, l.triangles, l.parts,
                   l.components);
    }
    ctx.exit_code = 0;
  });
}

}  // namespace boundlod::cli

// boundlod — the whole progressive mesh as a file (.blpm; byte layout in docs/blpm.md).
//
//   write_pm_file("bunny.blpm", PmFile{.parts = {{.name = "bunny", .pm = simplify(mesh).pm}}});
//   Mesh lod = extract_lod(read_pm_file("bunny.blpm").parts[0].pm, 1000);
//
// Positions, bounds and collapse positions are stored as float64, so a mesh extracted from the
// file is bit-identical to one extracted from the progressive mesh that was written.
#pragma once

#include <array>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "boundlod/simplify.h"

namespace boundlod {

struct PmPart {
  std::string name;
  std::string material;  // Material::name, or empty
  // Part to scene, column-major (mesh.h); affine. `pm`'s positions and bounds are in the part's
  // coordinates; `boundlod extract` reports bounds in the scene's (× transform_stretch).
  std::array<double, 16> transform{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  ProgressiveMesh pm;
};

// A whole part that may vanish onto the others (simplify_scene's order, docs/design.md "Whole
// parts"): `distance` is D, the certified distance from the input of this part and every earlier
// one to the input of the parts not yet in the order (rounded up; never decreasing).
struct PmPartRemoval {
  uint32_t part = 0;
  double distance = 0;
};

struct PmFile {
  std::vector<PmPart> parts;
  // Empty: no part may vanish. Only with every transform the identity (D is in the parts' frame).
  std::vector<PmPartRemoval> part_removals{};
};

// The order in which whole parts of `scene` may vanish onto the others, for PmFile::part_removals
// (certified as simplify_scene certifies it; empty with fewer than two parts with triangles or a
// part with a transform). `boundlod pm` stores it unless --keep-components.
std::vector<PmPartRemoval> part_removal_order(const Scene& scene);

// Atomic (temporary file + rename). Throws InputError when the file cannot be written, UsageError
// when a part's transform is not affine (is_affine in mesh.h) or, with part_removals, not the identity.
void write_pm_file(const std::filesystem::path& file, const PmFile& pm);
// Validates the magic, version, every size against the file length before allocating, every
// index, the checksum, and that every transform is affine; throws InputError("file", "byte N", reason) on any problem.
PmFile read_pm_file(const std::filesystem::path& file);

// One level of every part of a stored continuum, judged as OBJ and PLY store it: each part baked
// through its transform and rounded to float32 (extract_level with LevelOptions::bake), so bounds
// are in scene units. One file holding every part is within the largest of their bounds.
struct FileLevelOptions {
  // Shared by the parts in proportion to their size; 0: no target. A file with part_removals
  // shares it as simplify_scene does instead: one bound order, parts vanishing where cheaper.
  uint32_t target_triangles = 0;
  double max_error = std::numeric_limits<double>::infinity();  // scene units
  // Instead of max_error: this fraction of each part's bbox diagonal in the scene (0.005 = 0.5 %).
  double max_error_of_diagonal = std::numeric_limits<double>::infinity();
  // Certify each level as stored against its part's input (LevelOptions::certify); false: the
  // mapping bound only (faster; with an error limit, the level the mapping proves).
  bool certify = true;
};
struct FileLevel {
  Scene scene;                 // the parts at their levels, transforms kept (OBJ/PLY writers bake them)
  double bound = 0;            // the largest part's, each the smaller of its two proofs
  double mapping_bound = 0;    // the largest part's mapping bound as stored (rounding included)
  double certified_bound = 0;  // the largest part's certified bound (+inf: a part was not certified,
                               // as a part with a transform is not)
  uint64_t triangles = 0, input_triangles = 0;
  size_t parts_removed = 0;  // parts that vanished onto the others (not in `scene`)
  bool over_limit = false;   // some part's bound is above its limit: its float32 rounding alone is
};
FileLevel extract_file_level(const PmFile& file, const FileLevelOptions& options);

}  // namespace boundlod

// boundlod — the progressive-mesh file (.blpm, docs/blpm.md) as bytes (internal).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "boundlod/pm_file.h"

namespace boundlod::detail {

// FNV-1a, 64 bits, over `bytes` (the .blpm checksum).
uint64_t fnv1a64(std::string_view bytes);

// The version encode_blpm writes; decode_blpm also reads versions 1 and 2 (docs/blpm.md).
inline constexpr uint32_t kBlpmVersion = 3;
// Written instead when a part's continuum has a component removal (removal records); a file
// without one stays version 3, byte for byte.
inline constexpr uint32_t kBlpmRemovalVersion = 4;
// Written when the file has part removals (PmFile::part_removals, a trailer after the parts).
inline constexpr uint32_t kBlpmPartRemovalVersion = 5;
std::string encode_blpm(const PmFile& file);
// Validates everything before use; a problem is an InputError naming `name` and the byte offset.
PmFile decode_blpm(std::string_view bytes, const std::string& name);

}  // namespace boundlod::detail

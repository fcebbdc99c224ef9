// Small helpers shared by the benchmarks (not part of the library).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace boundlod::bench {

// The real models: $BOUNDLOD_MODELS, else ../shared/models beside the project (set by CMake).
inline std::filesystem::path models_dir() {
  if (const char* env = std::getenv("BOUNDLOD_MODELS"); env && *env) return env;
  return BOUNDLOD_DEFAULT_MODELS;
}

// "a,b,,c" → {"a", "b", "c"}.
inline std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= s.size()) {
    size_t end = s.find(',', start);
    if (end == std::string::npos) end = s.size();
    if (end > start) out.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace boundlod::bench

#include "support/models.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace boundlod::test {

std::filesystem::path models_dir() {
  if (const char* env = std::getenv("BOUNDLOD_MODELS"); env && *env) return env;
  return BOUNDLOD_DEFAULT_MODELS;
}

std::optional<std::filesystem::path> model_path(const std::string& name) {
  auto p = models_dir() / name;
  if (std::filesystem::exists(p)) return p;
  return std::nullopt;
}

std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "boundlod";
  auto dir = std::filesystem::temp_directory_path() / ("boundlod_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace boundlod::test

// boundlod — a read-only file mapping for the streaming readers (internal).
//
// load_source reads a file into memory, which the streaming readers must not do; a mapping gives
// them the same contiguous bytes (so the in-memory parsers run on it unchanged) while the kernel
// pages them in on demand. release_before() drops the pages behind the parser, so the resident
// size does not grow with the file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace boundlod::detail {

class MappedFile {
 public:
  // The checks of load_source (a regular file, not empty; InputError otherwise), without its size
  // limit: files larger than memory are the point.
  explicit MappedFile(const std::filesystem::path& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {data_, size_}; }
  const std::string& name() const { return name_; }
  // Releases the whole pages before `p` (a pointer into bytes()); reading them again pages them in.
  void release_before(const char* p);

 private:
  std::string name_;
  const char* data_ = nullptr;
  size_t size_ = 0;
  size_t released_ = 0;
};

}  // namespace boundlod::detail

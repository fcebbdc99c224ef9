#include "io/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "boundlod/error.h"

namespace boundlod::detail {
namespace {

// Releasing in steps of 64 MiB keeps the madvise calls rare; the resident size stays below that
// plus what the parser holds.
constexpr size_t kReleaseStep = size_t{64} << 20;

}  // namespace

MappedFile::MappedFile(const std::filesystem::path& path) : name_(path.string()) {
  // As load_source: a FIFO or device is refused before it is opened, and again on the descriptor.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(name_, "", errno == ENOENT ? "no such file" : std::string("cannot open: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw InputError(name_, "", "not a regular file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(name_, "", std::string("cannot open: ") + std::strerror(errno));
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(name_, "", "not a regular file");
  }
  size_ = static_cast<size_t>(st.st_size);
  if (size_ == 0) {
    ::close(fd);
    throw InputError(name_, "byte 0", "empty file");
  }
  void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
  const int err = errno;
  ::close(fd);  // the mapping keeps the file
  if (p == MAP_FAILED) throw InputError(name_, "", std::string("cannot map: ") + std::strerror(err));
  data_ = static_cast<const char*>(p);
  ::madvise(p, size_, MADV_SEQUENTIAL);
}

MappedFile::~MappedFile() {
  if (data_) ::munmap(const_cast<char*>(data_), size_);
}

void MappedFile::release_before(const char* p) {
  const auto page = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
  const size_t end = static_cast<size_t>(p - data_) / page * page;
  if (end < released_ + kReleaseStep) return;
  // A private read-only mapping of a file: dropped pages are read from the file again if touched.
  ::madvise(const_cast<char*>(data_) + released_, end - released_, MADV_DONTNEED);
  released_ = end;
}

}  // namespace boundlod::detail

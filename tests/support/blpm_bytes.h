// Tests that edit the bytes of an encoded .blpm file: rewrite its header's payload length and
// FNV-1a checksum to match the edited payload, so the decoder reaches the part that was changed.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "io/blpm.h"

namespace boundlod::test {

inline void reseal_blpm(std::string& bytes) {
  auto put_u64 = [&bytes](size_t at, uint64_t v) {
    for (size_t i = 0; i < 8; ++i) bytes[at + i] = static_cast<char>((v >> (8 * i)) & 0xff);
  };
  put_u64(16, bytes.size() - 32);  // payload length (the header is 32 bytes)
  put_u64(24, detail::fnv1a64(std::string_view(bytes).substr(32)));
}

}  // namespace boundlod::test

// Reading a GLB's accessors back in the LOD tests (tinygltf).
#pragma once

#include <tiny_gltf.h>

#include <cstring>
#include <vector>

namespace boundlod::test {

// Accessor `index` as `width` values of T per element, copied out of its buffer.
template <class T>
std::vector<T> read_accessor(const tinygltf::Model& m, int index, int width) {
  const tinygltf::Accessor& a = m.accessors[static_cast<size_t>(index)];
  const tinygltf::BufferView& v = m.bufferViews[static_cast<size_t>(a.bufferView)];
  const auto* base = m.buffers[static_cast<size_t>(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
  std::vector<T> out(a.count * static_cast<size_t>(width));
  std::memcpy(out.data(), base, out.size() * sizeof(T));
  return out;
}

}  // namespace boundlod::test

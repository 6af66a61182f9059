#pragma once
// FNV-1a 64-bit over raw bytes: the fixed hash behind metrics.json's state_hash.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace jointsim::core {

class Fnv1a64 {
 public:
  void AddBytes(const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
      hash_ ^= bytes[i];
      hash_ *= 0x100000001b3ULL;
    }
  }
  template <typename T>
  void Add(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    AddBytes(&value, sizeof(T));
  }
  uint64_t value() const { return hash_; }

 private:
  uint64_t hash_ = 0xcbf29ce484222325ULL;
};

}  // namespace jointsim::core

#pragma once

// FNV-1a 64 (Fowler, Noll, Vo): the one hash the suite uses for stream
// names, file digests and checksums. Incremental, so that several pieces
// (files, text) can be hashed as one.

#include <cstdint>
#include <string_view>

namespace hydestoc {

class Fnv1a64 {
 public:
  Fnv1a64& add(std::string_view bytes) {
    for (unsigned char c : bytes) {
      hash_ ^= c;
      hash_ *= 0x100000001b3ULL;
    }
    return *this;
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

inline std::uint64_t fnv1a64(std::string_view bytes) {
  return Fnv1a64().add(bytes).value();
}

}  // namespace hydestoc

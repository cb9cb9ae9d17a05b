#pragma once
// FNV-1a, 64 bits: the key a candidate's canonical text is cached and sent
// by, the check that every MPI rank reads the same instance files, and the
// digest of a candidate's probe selections. Not cryptographic: the inputs
// are our own, and a collision costs one wrongly skipped candidate at worst.

#include <cstdint>
#include <string_view>

namespace ails::evolve {

class ContentHash {
 public:
  void add(std::string_view bytes) {
    for (unsigned char c : bytes) addByte(c);
  }
  // The value's eight bytes, least significant first.
  void add(std::uint64_t value) {
    for (int i = 0; i < 8; ++i) addByte(static_cast<unsigned char>(value >> (8 * i)));
  }
  std::uint64_t value() const { return hash_; }

 private:
  void addByte(unsigned char c) {
    hash_ ^= c;
    hash_ *= 0x100000001b3ULL;
  }
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

inline std::uint64_t contentHash(std::string_view bytes) {
  ContentHash h;
  h.add(bytes);
  return h.value();
}

}  // namespace ails::evolve

#pragma once
// The persistent compile cache: object files on disk, keyed by everything the
// code depends on (canonical source, compile tier and pass pipeline, LLVM
// version, host CPU and features, and a hash of the code generator's own
// sources taken at configure time), so that a hit is loaded without lowering
// or optimising. Where: $AILS_JIT_CACHE (`off` disables it), else
// $XDG_CACHE_HOME/ails/jit, else $HOME/.cache/ails/jit. The directory is the
// user's own and trusted like the binary: an entry is checked for integrity
// (length and checksum), not for authenticity.
//
// An entry: "AILSJIT1", the key's and the object's lengths (8 bytes each,
// little endian), the SHA-256 of key and object, the key, the object. Writes
// go to a temporary file renamed into place, so that a reader sees a whole
// entry or none; a truncated or corrupt entry is a miss (and is replaced).
// An unusable directory is no cache, with one warning on stderr per process.
// Beyond kMaxCacheBytes the least recently used entries are removed.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace llvm {
class MemoryBuffer;
}

namespace ails::jit {

constexpr std::uintmax_t kMaxCacheBytes = 64ull << 20;

// The cache directory the environment names, or none when it is `off`.
std::optional<std::filesystem::path> cacheDirectory();

// The hash of the code generator's sources (jit/, dsl/, the solver's view and
// random stream), computed by CMake.
const char* generatorHash();

// Beyond `maxBytes` in `directory`, removes the least recently used files (by
// modification time, which a hit renews) down to three quarters of it. Every
// 32nd store of a process (the first among them) runs it with kMaxCacheBytes.
void evictOldest(const std::filesystem::path& directory, std::uintmax_t maxBytes);

class ObjectCache {
 public:
  // The object stored under `key`, or null (no entry, a damaged one, no cache).
  static std::unique_ptr<llvm::MemoryBuffer> load(const std::string& key);
  // Stores the object under `key`; true when it was written.
  static bool store(const std::string& key, std::string_view object);
  // The entry's file for `key` in `directory`.
  static std::filesystem::path entryPath(const std::filesystem::path& directory, const std::string& key);
};

}  // namespace ails::jit

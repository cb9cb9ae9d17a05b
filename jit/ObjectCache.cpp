#include "jit/ObjectCache.h"

#include "jit/GeneratorHash.h"

#include <llvm/ADT/StringExtras.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/SHA256.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>
#include <vector>

namespace ails::jit {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'A', 'I', 'L', 'S', 'J', 'I', 'T', '1'};
constexpr std::size_t kHeaderSize = sizeof kMagic + 8 + 8 + 32;
constexpr const char* kEntryExtension = ".rhobj";

std::array<std::uint8_t, 32> checksum(llvm::StringRef key, llvm::StringRef object) {
  llvm::SHA256 sha;
  sha.update(key);
  sha.update(object);
  return sha.final();
}

void putLength(std::string& out, std::uint64_t value) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}
std::uint64_t getLength(const char* in) {
  std::uint64_t value = 0;
  for (int i = 0; i < 8; ++i) value |= static_cast<std::uint64_t>(static_cast<unsigned char>(in[i])) << (8 * i);
  return value;
}

void warnOnce(const fs::path& directory, const std::string& why) {
  static std::atomic<bool> warned{false};
  if (warned.exchange(true)) return;
  std::fprintf(stderr, "ails: warning: the JIT compile cache in %s is not used (%s)\n", directory.c_str(), why.c_str());
}

}  // namespace

void evictOldest(const fs::path& directory, std::uintmax_t maxBytes) {
  struct Entry {
    fs::file_time_type time;
    std::uintmax_t size;
    fs::path path;
  };
  std::vector<Entry> entries;
  std::uintmax_t total = 0;
  std::error_code error;
  const fs::file_time_type recently = fs::file_time_type::clock::now() - std::chrono::minutes(10);
  for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
    std::error_code entryError;
    if (!it->is_regular_file(entryError)) continue;
    const std::uintmax_t size = it->file_size(entryError);
    const fs::file_time_type time = it->last_write_time(entryError);
    if (entryError) continue;
    // Another process may be writing it; a crashed writer's is old.
    const bool beingWritten = it->path().filename().string().find(".tmp.") != std::string::npos && time > recently;
    if (beingWritten) continue;
    entries.push_back({time, size, it->path()});
    total += size;
  }
  if (total <= maxBytes) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.time < b.time; });
  for (const Entry& entry : entries) {
    if (total <= maxBytes / 4 * 3) break;
    if (fs::remove(entry.path, error)) total -= entry.size;
  }
}

std::optional<fs::path> cacheDirectory() {
  const auto variable = [](const char* name) -> std::string {
    const char* value = std::getenv(name);
    return value ? value : "";
  };
  const std::string chosen = variable("AILS_JIT_CACHE");
  if (chosen == "off") return std::nullopt;
  if (!chosen.empty()) return fs::path(chosen);
  if (const std::string xdg = variable("XDG_CACHE_HOME"); !xdg.empty() && fs::path(xdg).is_absolute())
    return fs::path(xdg) / "ails" / "jit";
  if (const std::string home = variable("HOME"); !home.empty()) return fs::path(home) / ".cache" / "ails" / "jit";
  return std::nullopt;
}

const char* generatorHash() { return AILS_JIT_GENERATOR_HASH; }

fs::path ObjectCache::entryPath(const fs::path& directory, const std::string& key) {
  const auto digest = llvm::SHA256::hash(llvm::arrayRefFromStringRef(key));
  return directory / (llvm::toHex(digest, /*LowerCase=*/true) + kEntryExtension);
}

std::unique_ptr<llvm::MemoryBuffer> ObjectCache::load(const std::string& key) {
  const auto directory = cacheDirectory();
  if (!directory) return nullptr;
  const fs::path path = entryPath(*directory, key);
  auto file = llvm::MemoryBuffer::getFile(path.string(), /*IsText=*/false, /*RequiresNullTerminator=*/false);
  if (!file) return nullptr;
  const llvm::StringRef data = (*file)->getBuffer();
  if (data.size() < kHeaderSize || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) return nullptr;
  const std::uint64_t keyLength = getLength(data.data() + sizeof kMagic);
  const std::uint64_t objectLength = getLength(data.data() + sizeof kMagic + 8);
  if (keyLength != key.size() || objectLength != data.size() - kHeaderSize - keyLength) return nullptr;
  const llvm::StringRef storedKey = data.substr(kHeaderSize, keyLength);
  const llvm::StringRef object = data.substr(kHeaderSize + keyLength);
  const auto sum = checksum(storedKey, object);
  if (std::memcmp(sum.data(), data.data() + sizeof kMagic + 16, sum.size()) != 0 || storedKey != key) return nullptr;
  std::error_code ignored;
  fs::last_write_time(path, fs::file_time_type::clock::now(), ignored);  // recently used: evicted last
  return llvm::MemoryBuffer::getMemBufferCopy(object, "cached-heuristic");
}

bool ObjectCache::store(const std::string& key, std::string_view object) {
  const auto directory = cacheDirectory();
  if (!directory) return false;
  std::error_code error;
  fs::create_directories(*directory, error);
  if (error) {
    warnOnce(*directory, error.message());
    return false;
  }
  std::string entry(kMagic, sizeof kMagic);
  putLength(entry, key.size());
  putLength(entry, object.size());
  const auto sum = checksum(key, llvm::StringRef(object.data(), object.size()));
  entry.append(reinterpret_cast<const char*>(sum.data()), sum.size());
  entry += key;
  entry.append(object.data(), object.size());

  static std::atomic<long long> writes{0};
  const long long write = writes++;
  const fs::path path = entryPath(*directory, key);
  fs::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(write);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(entry.data(), static_cast<std::streamsize>(entry.size()));
    out.close();
    if (!out) {
      fs::remove(temporary, error);
      warnOnce(*directory, "cannot write " + temporary.filename().string());
      return false;
    }
  }
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove(temporary, error);
    warnOnce(*directory, error.message());
    return false;
  }
  if (write % 32 == 0) evictOldest(*directory, kMaxCacheBytes);
  return true;
}

}  // namespace ails::jit

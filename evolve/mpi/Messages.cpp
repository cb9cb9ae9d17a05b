#include "evolve/mpi/Messages.h"

#include "evolve/ContentHash.h"
#include "solver/InputError.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <type_traits>

namespace ails::evolve::mpi {
namespace {

class Writer {
 public:
  template <class T>
  Writer& put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof value);
    return *this;
  }
  Writer& put(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    return *this;
  }
  std::vector<char> take() { return std::move(bytes_); }

 private:
  std::vector<char> bytes_;
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof value);
    at_ += sizeof value;
    return value;
  }
  std::string text() {
    const auto size = get<std::uint64_t>();
    need(size);
    std::string s(bytes_.data() + at_, size);
    at_ += size;
    return s;
  }
  void end() const {
    if (at_ != bytes_.size())
      throw std::runtime_error("MPI message: " + std::to_string(bytes_.size() - at_) + " bytes left over");
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) throw std::runtime_error("MPI message: ends early");
  }
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<char> encode(const ConfigMessage& m) {
  Writer w;
  w.put(m.configJson).put<std::uint64_t>(m.instanceHashes.size());
  for (auto h : m.instanceHashes) w.put(h);
  w.put<std::int32_t>(m.threads).put(m.heartbeatSeconds).put(m.timeoutSeconds);
  return w.take();
}

ConfigMessage decodeConfig(const std::vector<char>& bytes) {
  Reader r(bytes);
  ConfigMessage m;
  m.configJson = r.text();
  const auto count = r.get<std::uint64_t>();
  if (count > bytes.size()) throw std::runtime_error("MPI message: bad instance count");
  for (std::uint64_t i = 0; i < count; ++i) m.instanceHashes.push_back(r.get<std::uint64_t>());
  m.threads = r.get<std::int32_t>();
  m.heartbeatSeconds = r.get<double>();
  m.timeoutSeconds = r.get<double>();
  r.end();
  return m;
}

std::vector<char> encode(const ReadyMessage& m) {
  return Writer().put<std::int32_t>(m.threads).put(m.host).put(m.error).take();
}

ReadyMessage decodeReady(const std::vector<char>& bytes) {
  Reader r(bytes);
  ReadyMessage m;
  m.threads = r.get<std::int32_t>();
  m.host = r.text();
  m.error = r.text();
  r.end();
  return m;
}

std::vector<char> encode(const TaskMessage& m) {
  Writer w;
  w.put<std::int64_t>(m.candidate).put<std::int32_t>(m.job).put(m.programHash).put<std::uint8_t>(m.hasSource);
  if (m.hasSource) w.put(m.source.fileName).put(m.source.text);
  return w.take();
}

TaskMessage decodeTask(const std::vector<char>& bytes) {
  Reader r(bytes);
  TaskMessage m;
  m.candidate = r.get<std::int64_t>();
  m.job = r.get<std::int32_t>();
  m.programHash = r.get<std::uint64_t>();
  m.hasSource = r.get<std::uint8_t>() != 0;
  if (m.hasSource) {
    m.source.fileName = r.text();
    m.source.text = r.text();
  }
  r.end();
  return m;
}

std::vector<char> encode(const TaskResult& m) {
  const JobResult& j = m.result;
  Writer w;
  w.put<std::int64_t>(m.candidate).put<std::int32_t>(m.job);
  w.put(j.cost)
      .put(j.gap)
      .put<std::int64_t>(j.iterations)
      .put<std::int64_t>(j.iterationOfBest)
      .put(j.seconds)
      .put(j.cpuSeconds);
  w.put<std::int64_t>(j.faults.calls).put<std::int64_t>(j.faults.invalidIds).put<std::int64_t>(j.faults.underfilled);
  w.put<std::int64_t>(j.faults.fallbackCustomers).put<std::int64_t>(j.faults.faultedCalls);
  w.put(j.lastFault).put(j.error);
  return w.take();
}

TaskResult decodeResult(const std::vector<char>& bytes) {
  Reader r(bytes);
  TaskResult m;
  JobResult& j = m.result;
  m.candidate = r.get<std::int64_t>();
  m.job = r.get<std::int32_t>();
  j.cost = r.get<double>();
  j.gap = r.get<double>();
  j.iterations = r.get<std::int64_t>();
  j.iterationOfBest = r.get<std::int64_t>();
  j.seconds = r.get<double>();
  j.cpuSeconds = r.get<double>();
  j.faults.calls = r.get<std::int64_t>();
  j.faults.invalidIds = r.get<std::int64_t>();
  j.faults.underfilled = r.get<std::int64_t>();
  j.faults.fallbackCustomers = r.get<std::int64_t>();
  j.faults.faultedCalls = r.get<std::int64_t>();
  j.lastFault = r.text();
  j.error = r.text();
  r.end();
  return m;
}

std::uint64_t fileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw solver::InputError(path + ": cannot read");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return contentHash(bytes);
}

}  // namespace ails::evolve::mpi

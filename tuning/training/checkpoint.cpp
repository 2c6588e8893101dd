#include "tuning/training/checkpoint.h"

#include <fmt/format.h>

#include <cstring>

#include "sim/base/fnv.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"

namespace hydestoc {
namespace {

constexpr std::string_view kMagic = "hydestoc-checkpoint";
constexpr std::uint64_t kVersion = 2;  // 2: the best validation's precision error

}  // namespace

CheckpointWriter::CheckpointWriter(std::uint64_t fingerprint) {
  bytes_.append(kMagic);
  u64(kVersion);
  u64(fingerprint);
}

void CheckpointWriter::u64(std::uint64_t v) {
  bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
}

void CheckpointWriter::f64(double v) {
  bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
}

void CheckpointWriter::text(const std::string& s) {
  u64(s.size());
  bytes_.append(s);
}

void CheckpointWriter::floats(const float* data, std::size_t n) {
  bytes_.append(reinterpret_cast<const char*>(data), n * sizeof(float));
}

void CheckpointWriter::matrix(const Eigen::MatrixXf& m) {
  u64(static_cast<std::uint64_t>(m.rows()));
  u64(static_cast<std::uint64_t>(m.cols()));
  floats(m.data(), static_cast<std::size_t>(m.size()));
}

void CheckpointWriter::vector(const Eigen::VectorXf& v) {
  u64(static_cast<std::uint64_t>(v.size()));
  floats(v.data(), static_cast<std::size_t>(v.size()));
}

void CheckpointWriter::layers(const std::vector<Mlp<float>::Layer>& layers) {
  u64(layers.size());
  for (const auto& layer : layers) {
    matrix(layer.w);
    vector(layer.b);
  }
}

void CheckpointWriter::network(const Mlp<float>& net) {
  layers(net.layers());
}

void CheckpointWriter::replay(const ReplayBuffer& buffer) {
  u64(static_cast<std::uint64_t>(buffer.size()));
  for (std::int64_t i = 0; i < buffer.size(); ++i) {
    const ReplayBuffer::Transition t = buffer.transition(i);
    vector(t.state);
    vector(t.action);
    floats(&t.reward, 1);
    vector(t.next_state);
    u64(t.done ? 1 : 0);
  }
}

void CheckpointWriter::save(const std::filesystem::path& file) {
  const std::uint64_t checksum = fnv1a64(bytes_);
  u64(checksum);
  write_file_atomically(file, bytes_);
}

CheckpointReader::CheckpointReader(const std::filesystem::path& file, std::uint64_t fingerprint)
    : file_(file), bytes_(read_file(file)) {
  if (bytes_.size() < kMagic.size() + 3 * sizeof(std::uint64_t) ||
      bytes_.compare(0, kMagic.size(), kMagic) != 0)
    refuse("not a hydestoc training checkpoint");
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes_.data() + bytes_.size() - sizeof stored, sizeof stored);
  bytes_.resize(bytes_.size() - sizeof stored);
  if (fnv1a64(bytes_) != stored)
    refuse("checksum mismatch (truncated or corrupted)");
  at_ = kMagic.size();
  if (const std::uint64_t version = u64(); version != kVersion)
    refuse(fmt::format("version {} (this build reads {})", version, kVersion));
  if (const std::uint64_t theirs = u64(); theirs != fingerprint) {
    refuse(fmt::format(
        "written by another training configuration (fingerprint {:016x}, this one {:016x}); "
        "resume with the options it was started with, or remove the folder",
        theirs, fingerprint));
  }
}

void CheckpointReader::refuse(const std::string& why) const {
  throw InputError(fmt::format("{}: cannot resume: {}", file_.string(), why));
}

void CheckpointReader::take(void* out, std::size_t n) {
  if (bytes_.size() - at_ < n)
    refuse("ends early");
  std::memcpy(out, bytes_.data() + at_, n);
  at_ += n;
}

std::uint64_t CheckpointReader::u64() {
  std::uint64_t v = 0;
  take(&v, sizeof v);
  return v;
}

double CheckpointReader::f64() {
  double v = 0;
  take(&v, sizeof v);
  return v;
}

std::string CheckpointReader::text() {
  const std::uint64_t n = u64();
  if (n > bytes_.size() - at_)
    refuse("ends early");
  std::string s = bytes_.substr(at_, n);
  at_ += n;
  return s;
}

void CheckpointReader::floats(float* data, std::size_t n) {
  take(data, n * sizeof(float));
}

void CheckpointReader::matrix(Eigen::MatrixXf& m) {
  const std::uint64_t rows = u64(), cols = u64();
  if (rows != static_cast<std::uint64_t>(m.rows()) || cols != static_cast<std::uint64_t>(m.cols()))
    refuse(fmt::format("a {}x{} matrix where {}x{} was expected", rows, cols, m.rows(), m.cols()));
  floats(m.data(), static_cast<std::size_t>(m.size()));
}

void CheckpointReader::vector(Eigen::VectorXf& v) {
  if (const std::uint64_t n = u64(); n != static_cast<std::uint64_t>(v.size()))
    refuse(fmt::format("a vector of {} where {} was expected", n, v.size()));
  floats(v.data(), static_cast<std::size_t>(v.size()));
}

void CheckpointReader::layers(std::vector<Mlp<float>::Layer>& layers) {
  if (const std::uint64_t n = u64(); n != layers.size())
    refuse(fmt::format("{} layers where {} were expected", n, layers.size()));
  for (auto& layer : layers) {
    matrix(layer.w);
    vector(layer.b);
  }
}

void CheckpointReader::network(Mlp<float>& net) {
  layers(net.layers());
}

void CheckpointReader::replay(ReplayBuffer& buffer) {
  const std::uint64_t n = u64();
  if (n > static_cast<std::uint64_t>(buffer.capacity()))
    refuse(fmt::format("{} transitions for a replay of {}", n, buffer.capacity()));
  ReplayBuffer::Transition t{Eigen::VectorXf(buffer.state_size()),
                             Eigen::VectorXf(buffer.action_size()), 0.0f,
                             Eigen::VectorXf(buffer.state_size()), false};
  for (std::uint64_t i = 0; i < n; ++i) {
    vector(t.state);
    vector(t.action);
    floats(&t.reward, 1);
    vector(t.next_state);
    t.done = u64() != 0;
    buffer.add(t.state, t.action, t.reward, t.next_state, t.done);
  }
}

void CheckpointReader::finish() {
  if (at_ != bytes_.size())
    refuse("trailing bytes");
}

}  // namespace hydestoc

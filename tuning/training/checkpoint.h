#pragma once

// A training checkpoint: everything the trainer needs to go on as if it had
// never stopped (networks, targets, Adam moments, replay, noise, random
// streams, the files written so far), in one binary file:
//   "hydestoc-checkpoint" version fingerprint payload... fnv1a64
// The fingerprint names the training configuration; a file written by
// another configuration, or truncated, or corrupted, is refused naming the
// file and the fault. Written atomically, so a kill leaves the last one.

#include <Eigen/Dense>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "components/ddpg/mlp.h"
#include "components/ddpg/replay_buffer.h"

namespace hydestoc {

/// Appends values in host byte order (a checkpoint is read by the build and
/// machine that wrote it, like the determinism it serves).
class CheckpointWriter {
 public:
  explicit CheckpointWriter(std::uint64_t fingerprint);
  void u64(std::uint64_t v);
  void f64(double v);
  void text(const std::string& s);
  void floats(const float* data, std::size_t n);
  void matrix(const Eigen::MatrixXf& m);
  void vector(const Eigen::VectorXf& v);
  void network(const Mlp<float>& net);
  void layers(const std::vector<Mlp<float>::Layer>& layers);
  void replay(const ReplayBuffer& buffer);
  /// Adds the checksum and writes the file atomically.
  void save(const std::filesystem::path& file);

 private:
  std::string bytes_;
};

/// Reads what a CheckpointWriter wrote, in the same order; every read is
/// bounds- and shape-checked against what the caller expects.
class CheckpointReader {
 public:
  /// Refuses a missing, truncated or corrupted file, or one with another
  /// fingerprint.
  CheckpointReader(const std::filesystem::path& file, std::uint64_t fingerprint);
  std::uint64_t u64();
  double f64();
  std::string text();
  void floats(float* data, std::size_t n);
  void matrix(Eigen::MatrixXf& m);
  void vector(Eigen::VectorXf& v);
  void network(Mlp<float>& net);
  void layers(std::vector<Mlp<float>::Layer>& layers);
  void replay(ReplayBuffer& buffer);
  /// Refuses trailing bytes.
  void finish();

 private:
  [[noreturn]] void refuse(const std::string& why) const;
  void take(void* out, std::size_t n);

  std::filesystem::path file_;
  std::string bytes_;
  std::size_t at_ = 0;
};

}  // namespace hydestoc

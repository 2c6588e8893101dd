#pragma once

// A recording in the layout of ROS 2 Humble's rosbag2 "sqlite3" storage: a
// folder with metadata.yaml (bag metadata version 5) and one <folder>_0.db3
// (schema 3: tables schema, metadata, topics, messages), so that `ros2 bag
// info` and rosbag2's readers take it. Each message is the serialized
// sample as it came over the wire (CDR, with its encapsulation header) and
// its receive time in nanoseconds since the epoch.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace hydestoc::record {

/// A topic of a bag, with ROS's names (ros_names.h).
struct BagTopic {
  std::string name;                  ///< e.g. /hydestoc/vehicle_state
  std::string type;                  ///< e.g. hydestoc/msg/VehicleState
  std::string offered_qos_profiles;  ///< rosbag2's YAML of the writers' QoS
};

/// The bag's storage, opened and owned; closed in the destructor.
class BagDatabase {
 public:
  BagDatabase(const std::filesystem::path& file, bool writable);
  ~BagDatabase();
  BagDatabase(const BagDatabase&) = delete;
  BagDatabase& operator=(const BagDatabase&) = delete;
  /// Runs SQL that returns nothing; throws naming the file.
  void exec(const char* sql) const;
  /// A prepared statement, finalized with the database.
  sqlite3_stmt* prepare(const char* sql);
  const std::filesystem::path& file() const { return file_; }
  /// Throws naming the file and `what`, with SQLite's message.
  [[noreturn]] void fail(const char* what) const;

 private:
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
  std::vector<sqlite3_stmt*> statements_;
};

/// Writes a bag into `folder` (which must exist; the caller stages it). The
/// .db3 is named after `bag_name`, as rosbag2 names it after the bag.
class BagWriter {
 public:
  BagWriter(const std::filesystem::path& folder, const std::string& bag_name,
            std::vector<BagTopic> topics);
  /// Adds a message of topics[topic].
  void add(std::size_t topic, std::int64_t receive_ns, std::span<const std::uint8_t> data);
  /// Commits the messages and writes metadata.yaml.
  void finish();
  std::uint64_t message_count() const { return total_; }

 private:
  void commit();

  std::filesystem::path folder_;
  std::string db_name_;
  std::vector<BagTopic> topics_;
  std::vector<std::uint64_t> counts_;
  BagDatabase db_;
  sqlite3_stmt* insert_ = nullptr;
  std::uint64_t total_ = 0, pending_ = 0;
  std::int64_t first_ns_ = 0, last_ns_ = 0;
};

/// One message read back.
struct BagMessage {
  std::int64_t id;  ///< its row in the database, for a refusal to name
  const BagTopic& topic;
  std::int64_t receive_ns;
  std::span<const std::uint8_t> data;
};

/// Reads a bag written in this layout: metadata.yaml first (its version,
/// storage and file checked), its topics and message counts against the
/// database's, then the database's messages in the order they were
/// recorded. Anything else is refused (InputError naming the file
/// and what was expected).
class BagReader {
 public:
  explicit BagReader(const std::filesystem::path& folder);
  const std::vector<BagTopic>& topics() const { return topics_; }
  /// The message count metadata.yaml gives for each of topics().
  const std::vector<std::uint64_t>& metadata_counts() const { return metadata_counts_; }
  void for_each(const std::function<void(const BagMessage&)>& visit);

 private:
  std::filesystem::path folder_;
  std::filesystem::path db_file_;
  std::vector<BagTopic> topics_;
  std::vector<std::int64_t> topic_ids_;
  std::vector<std::uint64_t> metadata_counts_;
};

}  // namespace hydestoc::record

#include "components/record/bag.h"

#include <fmt/format.h>
#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"

namespace hydestoc::record {
namespace {

constexpr int kMetadataVersion = 5;  // rosbag2 of Humble
constexpr int kSchemaVersion = 3;
constexpr const char* kDistro = "humble";
constexpr std::uint64_t kCommitEvery = 2000;  // messages per transaction

// Humble's sqlite3 storage, table by table.
constexpr const char* kSchema =
    "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL);"
    "CREATE TABLE metadata(id INTEGER PRIMARY KEY,metadata_version INTEGER NOT NULL,"
    "metadata TEXT NOT NULL);"
    "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
    "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL);"
    "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,"
    "timestamp INTEGER NOT NULL,data BLOB NOT NULL);"
    "CREATE INDEX timestamp_idx ON messages (timestamp ASC);";

/// A YAML double-quoted scalar.
std::string yaml_quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n')
      out += "\\n";
    else if (c == '"' || c == '\\')
      out += std::string("\\") + c;
    else
      out += c;
  }
  return out + "\"";
}

/// A text column; a NULL (a database of another layout) is refused.
std::string column_text(const BagDatabase& db, sqlite3_stmt* s, int column, const char* name) {
  const unsigned char* text = sqlite3_column_text(s, column);
  if (text == nullptr)
    throw InputError(fmt::format("{}: a topic without its {}", db.file().string(), name));
  return reinterpret_cast<const char*>(text);
}

}  // namespace

BagDatabase::BagDatabase(const std::filesystem::path& file, bool writable) : file_(file) {
  const int flags = writable ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READONLY;
  if (sqlite3_open_v2(file.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string why = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);  // a handle is returned even on failure
    db_ = nullptr;
    throw InputError(fmt::format("{}: {} ({})", file.string(),
                                 writable ? "cannot create it" : "cannot open it", why));
  }
}

BagDatabase::~BagDatabase() {
  for (sqlite3_stmt* s : statements_)
    sqlite3_finalize(s);
  sqlite3_close(db_);
}

void BagDatabase::fail(const char* what) const {
  throw InputError(fmt::format("{}: {} ({})", file_.string(), what,
                               db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory"));
}

void BagDatabase::exec(const char* sql) const {
  if (sqlite3_exec(db_, sql, nullptr, nullptr, nullptr) != SQLITE_OK)
    fail(sql);
}

sqlite3_stmt* BagDatabase::prepare(const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, sql, -1, &s, nullptr) != SQLITE_OK)
    fail(sql);
  statements_.push_back(s);
  return s;
}

BagWriter::BagWriter(const std::filesystem::path& folder, const std::string& bag_name,
                     std::vector<BagTopic> topics)
    : folder_(folder),
      db_name_(bag_name + "_0.db3"),
      topics_(std::move(topics)),
      counts_(topics_.size(), 0),
      db_(folder / db_name_, true) {
  // As rosbag2 writes: the journal in memory, no syncs (a bag is staged and
  // appears complete or not at all).
  db_.exec("PRAGMA journal_mode=MEMORY; PRAGMA synchronous=OFF;");
  db_.exec(kSchema);
  db_.exec(fmt::format("INSERT INTO schema VALUES({},'{}');", kSchemaVersion, kDistro).c_str());
  sqlite3_stmt* topic = db_.prepare(
      "INSERT INTO topics(id,name,type,serialization_format,offered_qos_profiles) "
      "VALUES(?,?,?,'cdr',?);");
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    sqlite3_bind_int64(topic, 1, static_cast<sqlite3_int64>(i + 1));
    sqlite3_bind_text(topic, 2, topics_[i].name.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(topic, 3, topics_[i].type.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(topic, 4, topics_[i].offered_qos_profiles.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(topic) != SQLITE_DONE)
      db_.fail("cannot add a topic");
    sqlite3_reset(topic);
  }
  insert_ = db_.prepare("INSERT INTO messages(topic_id,timestamp,data) VALUES(?,?,?);");
  db_.exec("BEGIN;");
}

void BagWriter::add(std::size_t topic, std::int64_t receive_ns,
                    std::span<const std::uint8_t> data) {
  sqlite3_bind_int64(insert_, 1, static_cast<sqlite3_int64>(topic + 1));
  sqlite3_bind_int64(insert_, 2, receive_ns);
  sqlite3_bind_blob64(insert_, 3, data.data(), data.size(), SQLITE_TRANSIENT);
  if (sqlite3_step(insert_) != SQLITE_DONE)
    db_.fail("cannot add a message");
  sqlite3_reset(insert_);
  if (total_ == 0)
    first_ns_ = receive_ns;
  first_ns_ = std::min(first_ns_, receive_ns);
  last_ns_ = std::max(last_ns_, receive_ns);
  ++counts_[topic];
  ++total_;
  if (++pending_ == kCommitEvery)
    commit();
}

void BagWriter::commit() {
  db_.exec("COMMIT; BEGIN;");
  pending_ = 0;
}

void BagWriter::finish() {
  db_.exec("COMMIT;");
  const std::int64_t duration = total_ == 0 ? 0 : last_ns_ - first_ns_;
  std::string topics;
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    topics += fmt::format(
        "    - topic_metadata:\n"
        "        name: {}\n"
        "        type: {}\n"
        "        serialization_format: cdr\n"
        "        offered_qos_profiles: {}\n"
        "      message_count: {}\n",
        topics_[i].name, topics_[i].type, yaml_quoted(topics_[i].offered_qos_profiles), counts_[i]);
  }
  write_file_atomically(folder_ / "metadata.yaml",
                        fmt::format("rosbag2_bagfile_information:\n"
                                    "  version: {}\n"
                                    "  storage_identifier: sqlite3\n"
                                    "  duration:\n    nanoseconds: {}\n"
                                    "  starting_time:\n    nanoseconds_since_epoch: {}\n"
                                    "  message_count: {}\n"
                                    "  topics_with_message_count:\n{}"
                                    "  compression_format: \"\"\n"
                                    "  compression_mode: \"\"\n"
                                    "  relative_file_paths:\n    - {}\n"
                                    "  files:\n"
                                    "    - path: {}\n"
                                    "      starting_time:\n        nanoseconds_since_epoch: {}\n"
                                    "      duration:\n        nanoseconds: {}\n"
                                    "      message_count: {}\n",
                                    kMetadataVersion, duration, first_ns_, total_, topics, db_name_,
                                    db_name_, first_ns_, duration, total_));
}

BagReader::BagReader(const std::filesystem::path& folder) : folder_(folder) {
  const std::filesystem::path meta_file = folder / "metadata.yaml";
  YAML::Node meta;
  try {
    meta = YAML::Load(read_file(meta_file))["rosbag2_bagfile_information"];
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}: not YAML ({})", meta_file.string(), e.what()));
  }
  auto field = [&](const char* name) {
    if (!meta || !meta[name])
      throw InputError(
          fmt::format("{}: no rosbag2_bagfile_information.{}", meta_file.string(), name));
    return meta[name];
  };
  try {
    if (field("version").as<int>() != kMetadataVersion)
      throw InputError(fmt::format("{}: version {}, expected {} (rosbag2 of Humble)",
                                   meta_file.string(), meta["version"].as<std::string>(),
                                   kMetadataVersion));
    if (field("storage_identifier").as<std::string>() != "sqlite3")
      throw InputError(fmt::format("{}: storage_identifier '{}', expected sqlite3",
                                   meta_file.string(),
                                   meta["storage_identifier"].as<std::string>()));
    const YAML::Node files = field("relative_file_paths");
    if (!files.IsSequence() || files.size() != 1)
      throw InputError(
          fmt::format("{}: relative_file_paths: expected one .db3", meta_file.string()));
    const std::string db_name = files[0].as<std::string>();
    if (db_name.find('/') != std::string::npos || db_name.empty() || db_name[0] == '.')
      throw InputError(fmt::format("{}: relative_file_paths: '{}' is not a file in the bag",
                                   meta_file.string(), db_name));
    db_file_ = folder / db_name;
    for (const YAML::Node& t : field("topics_with_message_count")) {
      const std::string name = t["topic_metadata"]["name"].as<std::string>();
      BagTopic topic{name, t["topic_metadata"]["type"].as<std::string>(),
                     t["topic_metadata"]["offered_qos_profiles"].as<std::string>()};
      topics_.push_back(topic);
      metadata_counts_.push_back(t["message_count"].as<std::uint64_t>());
    }
  } catch (const YAML::Exception& e) {
    throw InputError(
        fmt::format("{}: a field of the wrong form ({})", meta_file.string(), e.what()));
  }
  if (!std::filesystem::is_regular_file(db_file_))
    throw InputError(fmt::format("{}: no {}", meta_file.string(), db_file_.string()));
  // The database's topics must be metadata.yaml's.
  BagDatabase db(db_file_, false);
  sqlite3_stmt* s = db.prepare("SELECT id,name,type,serialization_format FROM topics;");
  topic_ids_.assign(topics_.size(), -1);
  int rc;
  while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
    const std::string name = column_text(db, s, 1, "name");
    const std::string type = column_text(db, s, 2, "type");
    const std::string format = column_text(db, s, 3, "serialization_format");
    std::size_t i = 0;
    while (i < topics_.size() && topics_[i].name != name)
      ++i;
    if (i == topics_.size() || topics_[i].type != type || format != "cdr")
      throw InputError(fmt::format("{}: topic {} ({}, {}) is not metadata.yaml's",
                                   db_file_.string(), name, type, format));
    topic_ids_[i] = sqlite3_column_int64(s, 0);
  }
  if (rc != SQLITE_DONE)
    db.fail("cannot read the topics");
  // Every topic and count of metadata.yaml must be the database's.
  sqlite3_stmt* counts = db.prepare("SELECT count(*) FROM messages WHERE topic_id = ?;");
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    if (topic_ids_[i] < 0)
      throw InputError(fmt::format("{}: no topic {}, which metadata.yaml lists", db_file_.string(),
                                   topics_[i].name));
    sqlite3_bind_int64(counts, 1, topic_ids_[i]);
    if (sqlite3_step(counts) != SQLITE_ROW)
      db.fail("cannot count the messages");
    const auto held = static_cast<std::uint64_t>(sqlite3_column_int64(counts, 0));
    sqlite3_reset(counts);
    if (held != metadata_counts_[i])
      throw InputError(fmt::format("{}: {} messages of {}, where metadata.yaml says {}",
                                   db_file_.string(), held, topics_[i].name, metadata_counts_[i]));
  }
}

void BagReader::for_each(const std::function<void(const BagMessage&)>& visit) {
  BagDatabase db(db_file_, false);
  sqlite3_stmt* s = db.prepare("SELECT id,topic_id,timestamp,data FROM messages ORDER BY id;");
  int rc;
  while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
    const std::int64_t topic_id = sqlite3_column_int64(s, 1);
    std::size_t i = 0;
    while (i < topic_ids_.size() && topic_ids_[i] != topic_id)
      ++i;
    if (i == topic_ids_.size())
      throw InputError(fmt::format("{}: a message of topic id {}, which is in no topic",
                                   db_file_.string(), topic_id));
    const auto* bytes = static_cast<const std::uint8_t*>(sqlite3_column_blob(s, 3));
    const auto size = static_cast<std::size_t>(sqlite3_column_bytes(s, 3));
    visit(BagMessage{
        sqlite3_column_int64(s, 0), topics_[i], sqlite3_column_int64(s, 2), {bytes, size}});
  }
  if (rc != SQLITE_DONE)
    db.fail("cannot read the messages");
}

}  // namespace hydestoc::record

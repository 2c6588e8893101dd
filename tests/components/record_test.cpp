// A rig's recording: the CDR reader against hand-made bytes of the IDL's
// layout (alignment, byte order, bounded strings, refusals), rosbag2's
// names, and a bag written and read back in rosbag2's sqlite3 layout.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstring>
#include <fstream>

#include "components/bus/dds.h"
#include "components/bus/ros_names.h"
#include "components/record/bag.h"
#include "components/record/cdr_reader.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"
#include "tests/test_support.h"

namespace hydestoc::record {
namespace {

using Bytes = std::vector<std::uint8_t>;

// A little-endian XCDR1 writer for the test's samples.
struct CdrBytes {
  Bytes bytes{0x00, 0x01, 0x00, 0x00};
  void align(std::size_t n) {
    while ((bytes.size() - 4) % n != 0)
      bytes.push_back(0);
  }
  template <typename T>
  CdrBytes& put(T v) {
    align(sizeof(T));
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    bytes.insert(bytes.end(), b, b + sizeof(T));
    return *this;
  }
  CdrBytes& text(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    bytes.insert(bytes.end(), s.begin(), s.end());
    bytes.push_back(0);
    return *this;
  }
};

TEST(CdrReader, ReadsFieldsAlignedToTheirSize) {
  CdrBytes in;
  in.put<std::uint32_t>(7).put<std::uint8_t>(1).put<double>(2.5).text("pid").put<std::int64_t>(-3);
  EXPECT_EQ(in.bytes.size(), 4u + 4 + 1 + 3 + 8 + 4 + 4 + 8);  // padded before each 8-byte field
  CdrReader r(in.bytes, "sample");
  EXPECT_EQ(r.u32(), 7u);
  EXPECT_TRUE(r.boolean());
  EXPECT_EQ(r.f64(), 2.5);
  EXPECT_EQ(r.text(24), "pid");
  EXPECT_EQ(r.i64(), -3);
  r.finish();
}

TEST(CdrReader, ReadsBigEndian) {
  const Bytes in{0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x02};
  CdrReader r(in, "sample");
  EXPECT_EQ(r.u32(), 0x0102u);
}

TEST(CdrReader, RefusesWhatIsNotTheLayout) {
  EXPECT_THROW(CdrReader(Bytes{0x00, 0x01}, "s"), InputError);              // no header
  EXPECT_THROW(CdrReader(Bytes{0x00, 0x02, 0x00, 0x00}, "s"), InputError);  // PL_CDR_BE
  CdrBytes shortened;
  shortened.put<std::uint32_t>(1);
  CdrReader r1(shortened.bytes, "s");
  r1.u32();
  EXPECT_THROW(r1.f64(), InputError);  // ends inside a field
  CdrBytes long_text;
  long_text.text("a name longer than eight");
  CdrReader r2(long_text.bytes, "s");
  EXPECT_THROW(r2.text(8), InputError);
  CdrBytes not_bool;
  not_bool.put<std::uint8_t>(2);
  CdrReader r3(not_bool.bytes, "s");
  EXPECT_THROW(r3.boolean(), InputError);
  CdrBytes extra;
  extra.put<std::uint32_t>(1).put<std::uint32_t>(2);
  CdrReader r4(extra.bytes, "s");
  r4.u32();
  EXPECT_THROW(r4.finish(), InputError);
  try {
    CdrReader r5(shortened.bytes, "a sample of /hydestoc/tick");
    r5.u32();
    r5.f64();
    ADD_FAILURE() << "read past the end";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/hydestoc/tick"), std::string::npos) << e.what();
  }
}

TEST(RosNames, AreRos2s) {
  EXPECT_EQ(bus::ros_topic_name("hydestoc_vehicle_state"), "/hydestoc/vehicle_state");
  EXPECT_EQ(bus::ros_type_name("hydestoc::msg::VehicleState"), "hydestoc/msg/VehicleState");
  const std::string qos = bus::offered_qos_profiles(bus::TopicQos{true, 16});
  EXPECT_NE(qos.find("depth: 16"), std::string::npos);
  EXPECT_NE(qos.find("durability: 1"), std::string::npos);  // transient local
  EXPECT_NE(bus::offered_qos_profiles(bus::TopicQos{false, 16}).find("durability: 2"),
            std::string::npos);
}

std::vector<BagTopic> two_topics() {
  return {{"/hydestoc/tick", "hydestoc/msg/Tick", bus::offered_qos_profiles({true, 16})},
          {"/hydestoc/step_done", "hydestoc/msg/StepDone", bus::offered_qos_profiles({false, 16})}};
}

std::filesystem::path write_bag(const std::string& name) {
  const std::filesystem::path dir = testing::temp_dir(name);
  BagWriter bag(dir, name, two_topics());
  bag.add(1, 300, Bytes{1, 2, 3});
  bag.add(0, 100, Bytes{4});
  bag.add(1, 200, Bytes{5, 6});
  bag.finish();
  return dir;
}

TEST(Bag, ReadsBackWhatWasWrittenInOrder) {
  const std::filesystem::path dir = write_bag("bag-order");
  BagReader bag(dir);
  ASSERT_EQ(bag.topics().size(), 2u);
  EXPECT_EQ(bag.topics()[0].type, "hydestoc/msg/Tick");
  EXPECT_EQ(bag.metadata_counts(), (std::vector<std::uint64_t>{1, 2}));
  std::vector<std::tuple<std::string, std::int64_t, Bytes>> seen;
  bag.for_each([&](const BagMessage& m) {
    seen.emplace_back(m.topic.name, m.receive_ns, Bytes(m.data.begin(), m.data.end()));
  });
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0], std::make_tuple(std::string("/hydestoc/step_done"), 300, Bytes{1, 2, 3}));
  EXPECT_EQ(seen[1], std::make_tuple(std::string("/hydestoc/tick"), 100, Bytes{4}));
  EXPECT_EQ(std::get<2>(seen[2]), (Bytes{5, 6}));
  // The metadata's span is the messages' receive times.
  const std::string meta = read_file(dir / "metadata.yaml");
  EXPECT_NE(meta.find("nanoseconds_since_epoch: 100"), std::string::npos) << meta;
  EXPECT_NE(meta.find("nanoseconds: 200"), std::string::npos) << meta;
  EXPECT_NE(meta.find("- bag-order_0.db3"), std::string::npos) << meta;
}

TEST(Bag, HasHumblesSqliteSchema) {
  const std::filesystem::path dir = write_bag("bag-schema");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2((dir / "bag-schema_0.db3").c_str(), &db, SQLITE_OPEN_READONLY, nullptr),
            SQLITE_OK);
  auto one = [&](const char* sql) {
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql, -1, &s, nullptr), SQLITE_OK) << sql;
    std::string out;
    while (s != nullptr && sqlite3_step(s) == SQLITE_ROW) {
      for (int c = 0; c < sqlite3_column_count(s); ++c)
        out += fmt::format("{}{}", c ? "|" : "",
                           reinterpret_cast<const char*>(sqlite3_column_text(s, c)));
      out += ";";
    }
    sqlite3_finalize(s);
    return out;
  };
  EXPECT_EQ(one("SELECT schema_version, ros_distro FROM schema"), "3|humble;");
  EXPECT_EQ(one("SELECT name FROM pragma_table_info('messages')"), "id;topic_id;timestamp;data;");
  EXPECT_EQ(one("SELECT name FROM pragma_table_info('topics')"),
            "id;name;type;serialization_format;offered_qos_profiles;");
  EXPECT_EQ(one("SELECT id, name, serialization_format FROM topics ORDER BY id"),
            "1|/hydestoc/tick|cdr;2|/hydestoc/step_done|cdr;");
  sqlite3_close(db);
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

TEST(Bag, RefusesAnotherLayoutNamingTheFile) {
  const std::filesystem::path dir = write_bag("bag-refused");
  const std::string meta = read_file(dir / "metadata.yaml");
  auto refused = [&](const std::string& changed, const std::string& expected) {
    write_text(dir / "metadata.yaml", changed);
    try {
      BagReader bag(dir);
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("metadata.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << what;
    }
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = meta;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  refused(replaced("version: 5", "version: 8"), "version 8");
  refused(replaced("storage_identifier: sqlite3", "storage_identifier: mcap"), "mcap");
  refused(replaced("- bag-refused_0.db3", "- ../elsewhere.db3"), "relative_file_paths");
  refused(replaced("- bag-refused_0.db3", "- gone_0.db3"), "gone_0.db3");
  refused("rosbag2_bagfile_information: [", "not YAML");
  refused(replaced("/hydestoc/tick", "/hydestoc/other"), "/hydestoc/tick");
  refused(replaced("message_count: 1\n", "message_count: 4\n"), "metadata.yaml says 4");
  std::filesystem::remove(dir / "metadata.yaml");
  EXPECT_THROW(BagReader{dir}, InputError);
}

}  // namespace
}  // namespace hydestoc::record

// drops.csv, the record of an overrun policy hold's drops: written in order
// of episode and step, read back the same, and refused by name where a row
// is not one.

#include "components/campaign/drops_csv.h"

#include <gtest/gtest.h>

#include <fstream>

#include "sim/base/input_error.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

std::filesystem::path written(const std::string& name, const std::string& text) {
  const std::filesystem::path file = testing::temp_dir("drops_csv") / name;
  std::ofstream(file) << text;
  return file;
}

TEST(DropsCsv, ReadsBackWhatItWrites) {
  const DroppedCommands drops{{0, {{37, {"ddpg", "pid"}}, {38, {"ddpg"}}}}, {4, {{0, {"pid"}}}}};
  const std::string text = drops_csv_text(drops);
  EXPECT_EQ(text, "episode,step,source\n0,37,ddpg\n0,37,pid\n0,38,ddpg\n4,0,pid\n");
  EXPECT_EQ(read_drops_csv(written("round.csv", text)), drops);
  EXPECT_EQ(drops_csv_text({}), "episode,step,source\n");
}

TEST(DropsCsv, RefusesARowThatIsNotADropNamingTheFileAndRow) {
  const auto refusal = [](const std::string& name, const std::string& text) {
    const std::filesystem::path file = written(name, text);
    try {
      read_drops_csv(file);
    } catch (const InputError& e) {
      return std::string(e.what()).substr(file.string().size());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal("neg.csv", "episode,step,source\n0,-1,ddpg\n"),
            ": row 2: step must be a whole number >= 0, got '-1'");
  EXPECT_EQ(refusal("frac.csv", "episode,step,source\n0.5,1,ddpg\n"),
            ": row 2: episode must be a whole number >= 0, got '0.5'");
  EXPECT_EQ(refusal("twice.csv", "episode,step,source\n0,1,ddpg\n0,1,ddpg\n"),
            ": row 3: episode 0 step 1 source ddpg is listed twice");
  EXPECT_EQ(refusal("empty.csv", "episode,step,source\n0,1,\n"), ": row 2: source is empty");
  EXPECT_EQ(refusal("column.csv", "episode,step\n0,1\n"), ": expected a column 'source'");
}

}  // namespace
}  // namespace hydestoc

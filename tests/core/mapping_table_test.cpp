// `bodyfollow explain`'s table: Table I's rows with the thresholds in force.
#include "bodyfollow/core/mapping_table.hpp"

#include <gtest/gtest.h>

namespace bodyfollow::core {
namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string all;
  for (const std::string& l : lines) all += l + "\n";
  return all;
}

TEST(MappingTable, HasTableIsRowsAndTheModesInForce) {
  ChannelModes modes = all_channels(ChannelMode::coupled);
  modes.base_sideways = ChannelMode::both;
  const MappingTable t = mapping_table(ControllerConfig{}, modes);
  ASSERT_EQ(t.rows.size(), 6u);
  EXPECT_EQ(t.rows[0].component, "Head");
  EXPECT_EQ(t.rows[1].component, "Arms");
  EXPECT_EQ(t.rows[2].component, "Torso");
  EXPECT_EQ(t.rows[2].mode, "coupled");
  EXPECT_EQ(t.rows[5].mode, "both");
}

TEST(MappingTable, ShowsTheThresholdsInForce) {
  ControllerConfig c;
  c.manipulation_coupling.x_max = 0.55;
  c.perception_coupling.activation_ratio = 0.6;
  const MappingTable t = mapping_table(c);
  EXPECT_NE(joined(t.rows[2].coupled).find("tilt > 0.432 rad"), std::string::npos)
      << joined(t.rows[2].coupled);
  EXPECT_NE(joined(t.rows[2].coupled).find("tilt < -0.588 rad"), std::string::npos);
  EXPECT_NE(joined(t.rows[3].coupled).find("pan > 0.744 rad"), std::string::npos);
  EXPECT_NE(joined(t.rows[4].coupled).find("x_ee > 0.55 m"), std::string::npos);
  EXPECT_NE(joined(t.rows[2].baseline).find("0.05 m per press"), std::string::npos);
}

}  // namespace
}  // namespace bodyfollow::core

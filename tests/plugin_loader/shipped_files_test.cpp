// SPDX-License-Identifier: BSD-3-Clause
// Files a plugin ships (nrtrack_shipped_file): the built vehicles carry their controllers'
// defaults byte for byte, an older descriptor without the table loads with none, and a corrupt
// table is refused with its reason.
#include <nrtrack/plugin_loader/registry.hpp>
#include <nrtrack/runlog/file_text.hpp>

#include <gtest/gtest.h>


namespace {

using nrtrack::plugins::Registry;
using nrtrack::runlog::read_file_text;

TEST(ShippedFiles, VehiclesCarryTheirControllerDefaults) {
  Registry r;
  r.load({NRTRACK_PLUGIN_DIR});
  for (const auto& [vehicle, controller] :
       {std::pair{"blimp", "nr"}, {"blimp", "nmpc"}, {"blimp", "fbl"}, {"quadrotor", "nr"},
        {"quadrotor", "nmpc"}}) {
    const auto& p = r.find(NRTRACK_KIND_VEHICLE, vehicle);
    const std::string relative = std::string("controllers/") + controller + ".yaml";
    const auto* f = p.shipped(relative);
    ASSERT_NE(f, nullptr) << vehicle << " does not ship " << relative;
    const std::string source =
        read_file_text(std::string(NRTRACK_SOURCE_DIR) + "/plugins/" + vehicle + "/" + relative);
    ASSERT_FALSE(source.empty());
    EXPECT_EQ(f->text, source) << vehicle << " " << relative;
    // Installed under the name --config takes.
    EXPECT_EQ(read_file_text(std::string(NRTRACK_CONFIG_DIR) + "/controllers/" + controller + "-" +
                        vehicle + ".yaml"),
              source);
  }
  EXPECT_EQ(r.find(NRTRACK_KIND_VEHICLE, "blimp").shipped("controllers/none.yaml"), nullptr);
}

TEST(ShippedFiles, OlderDescriptorLoadsWithNoneAndCorruptTableIsRefused) {
  Registry r;
  r.load({NRTRACK_SHIPPED_PLUGIN_DIR});
  ASSERT_EQ(r.plugins().size(), 1u);
  EXPECT_STREQ(r.plugins()[0].desc->name, "old_layout");
  EXPECT_TRUE(r.plugins()[0].files.empty());
  ASSERT_EQ(r.skipped().size(), 1u);
  EXPECT_NE(r.skipped()[0].reason.find("shipped-file table is malformed (count -1)"),
            std::string::npos)
      << r.skipped()[0].reason;
}

}  // namespace

// Where the bundled data is found: the environment, an installed layout, the source tree.
#include "d2k/io/data_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;

TEST(DataDir, InstalledLayoutIsShareD2kBesideBin) {
  const d2k::test::ScratchDir tmp("data_dir");
  const fs::path prefix = tmp.path();
  fs::create_directories(prefix / "bin");
  const std::string exe = (prefix / "bin" / "d2k").string();
  // no data installed yet
  EXPECT_EQ(d2k::installed_data_dir(exe), "");
  fs::create_directories(prefix / "share" / "d2k" / "mjcf_templates");
  EXPECT_EQ(d2k::installed_data_dir(exe), "");
  std::ofstream(prefix / "share" / "d2k" / "mjcf_templates" / "robot.xml") << "<mujoco/>\n";
  EXPECT_EQ(d2k::installed_data_dir(exe), (prefix / "share" / "d2k").string());
  EXPECT_EQ(d2k::installed_data_dir(""), "");
}

TEST(DataDir, EnvironmentThenSourceTree) {
  ::setenv("D2K_DATA_DIR", "/somewhere/else", 1);
  EXPECT_EQ(d2k::bundled_data_dir(), "/somewhere/else");
  ::setenv("D2K_DATA_DIR", "", 1);
  // the test binary is not installed: the source tree
  EXPECT_EQ(d2k::bundled_data_dir(), D2K_SOURCE_DIR);
  ::unsetenv("D2K_DATA_DIR");
  EXPECT_EQ(d2k::bundled_data_dir(), D2K_SOURCE_DIR);
}

}  // namespace

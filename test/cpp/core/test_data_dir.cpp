// The data-directory lookup (core/data_dir.h): environment first, then the set folder, then the
// folder next to the running program (this test runs from build/bin, next to build/share/corticomap).
#include "core/data_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <unistd.h>

#include "core/input_error.h"

namespace {

namespace fs = std::filesystem;

// Clears CORTICOMAP_DATA_DIR and the set folder for one test and restores them afterwards.
class DataDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* e = std::getenv("CORTICOMAP_DATA_DIR")) saved_ = e;
    unsetenv("CORTICOMAP_DATA_DIR");
    cm::set_data_directory("");
    tmp_ = fs::temp_directory_path() / ("cm_data_dir_test_" + std::to_string(::getpid()));
    fs::create_directories(tmp_);
  }
  void TearDown() override {
    if (saved_)
      setenv("CORTICOMAP_DATA_DIR", saved_->c_str(), 1);
    else
      unsetenv("CORTICOMAP_DATA_DIR");
    cm::set_data_directory("");
    fs::remove_all(tmp_);
  }
  std::optional<std::string> saved_;
  fs::path tmp_;
};

TEST_F(DataDirTest, EnvironmentComesFirst) {
  cm::set_data_directory(fs::temp_directory_path().string());
  setenv("CORTICOMAP_DATA_DIR", tmp_.c_str(), 1);
  EXPECT_EQ(cm::data_directory(), tmp_.string());
  EXPECT_EQ(cm::data_path("coils/x.json"), tmp_.string() + "/coils/x.json");
}

TEST_F(DataDirTest, EnvironmentNamingNoDirectoryIsAnInputError) {
  setenv("CORTICOMAP_DATA_DIR", (tmp_ / "missing").c_str(), 1);
  try {
    cm::data_directory();
    FAIL() << "expected InputError";
  } catch (const cm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("CORTICOMAP_DATA_DIR"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
}

TEST_F(DataDirTest, SetFolderWhenNoEnvironment) {
  cm::set_data_directory(tmp_.string());
  EXPECT_EQ(cm::data_directory(), tmp_.string());
}

// build/bin/test_core -> build/share/corticomap (CMake stages coils/ and robots/ there), also when
// the set folder does not exist.
TEST_F(DataDirTest, NextToTheProgram) {
  cm::set_data_directory((tmp_ / "missing").string());
  const fs::path dir = cm::data_directory();
  EXPECT_EQ(dir.filename(), "corticomap");
  EXPECT_EQ(dir.parent_path().filename(), "share");
  EXPECT_TRUE(fs::exists(dir / "robots" / "kuka-kr6-r700.json")) << dir;
  EXPECT_TRUE(fs::exists(dir / "coils" / "MagStim-70.json")) << dir;
}

}  // namespace

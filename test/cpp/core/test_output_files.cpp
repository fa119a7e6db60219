// core/output_files.h: outputs never alias inputs or each other, special files are refused,
// symlinks are written through, several outputs appear together or not at all, and a signal
// removes the temporaries.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "core/input_error.h"
#include "core/output_files.h"
#include "core_fixtures.h"
#include "input_error_message.h"

namespace cm {
namespace {

using cm::test::message_of;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(OutputFiles, OneOutputIsWrittenWholeAndNoTemporaryRemains) {
  const std::string d = test::temp_dir();
  write_output_text(d + "/a.json", "{}\n");
  EXPECT_EQ(test::slurp(d + "/a.json"), "{}\n");
  EXPECT_EQ(test::listing(d), std::vector<std::string>{"a.json"});
}

TEST(OutputFiles, AnOutputThatIsAnInputIsRefusedBeforeAnythingIsWritten) {
  const std::string d = test::temp_dir();
  test::spit(d + "/cal.csv", "A11\n1\n");
  const std::string m = message_of([&] { OutputFiles o({{"--data", d + "/cal.csv"}}, {{"--out", d + "/cal.csv"}}); });
  EXPECT_TRUE(contains(m, "--out") && contains(m, "--data") && contains(m, "cal.csv")) << m;
  // the same file reached by another spelling, a symlink, or a hard link
  std::filesystem::create_directory(d + "/sub");
  std::filesystem::create_symlink(d + "/cal.csv", d + "/link.csv");
  std::filesystem::create_hard_link(d + "/cal.csv", d + "/hard.csv");
  for (const std::string& out : {d + "/sub/../cal.csv", d + "/link.csv", d + "/hard.csv"})
    EXPECT_THROW(OutputFiles({{"--data", d + "/cal.csv"}}, {{"--out", out}}), InputError) << out;
  EXPECT_THROW(OutputFiles({{"--data", d + "/link.csv"}}, {{"--out", d + "/cal.csv"}}), InputError);
  EXPECT_EQ(test::slurp(d + "/cal.csv"), "A11\n1\n");
  EXPECT_EQ(test::listing(d), (std::vector<std::string>{"cal.csv", "hard.csv", "link.csv", "sub"}));
}

TEST(OutputFiles, TwoOutputsOnOnePathAreRefused) {
  const std::string d = test::temp_dir();
  const std::string m = message_of([&] {
    OutputFiles o({}, {{"--out", d + "/x.json"}, {"--summary", d + "/./x.json"}});
  });
  EXPECT_TRUE(contains(m, "--summary") && contains(m, "--out")) << m;
  EXPECT_TRUE(test::listing(d).empty());
}

TEST(OutputFiles, SpecialFilesFoldersAndMissingFoldersAreRefused) {
  const std::string d = test::temp_dir();
  ASSERT_EQ(::mkfifo((d + "/fifo").c_str(), 0600), 0);
  EXPECT_TRUE(contains(message_of([&] { OutputFiles o({}, {{"--out", d + "/fifo"}}); }), "FIFO"));
  EXPECT_TRUE(contains(message_of([&] { OutputFiles o({}, {{"--out", "/dev/null"}}); }), "device"));
  EXPECT_TRUE(contains(message_of([&] { OutputFiles o({}, {{"--out", d}}); }), "folder"));
  EXPECT_TRUE(contains(message_of([&] { OutputFiles o({}, {{"--out", d + "/"}}); }), "folder"));
  EXPECT_TRUE(contains(message_of([&] { OutputFiles o({}, {{"--out", d + "/no/x.csv"}}); }), "does not exist"));
  EXPECT_THROW(write_output_text(d + "/fifo", "x"), InputError);  // also without a declared set
  EXPECT_EQ(test::listing(d), std::vector<std::string>{"fifo"});
}

TEST(OutputFiles, ReadOnlyOutputsAndFoldersAreRefusedUnlessRoot) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write read-only files";
  const std::string d = test::temp_dir();
  test::spit(d + "/ro.csv", "keep");
  ::chmod((d + "/ro.csv").c_str(), 0444);
  EXPECT_TRUE(contains(message_of([&] { OutputFiles o({}, {{"--out", d + "/ro.csv"}}); }), "read-only"));
  std::filesystem::create_directory(d + "/locked");
  ::chmod((d + "/locked").c_str(), 0555);
  EXPECT_TRUE(contains(message_of([&] { OutputFiles o({}, {{"--out", d + "/locked/x.csv"}}); }), "not writable"));
}

TEST(OutputFiles, ASymlinkIsWrittenThroughAndStaysALink) {
  const std::string d = test::temp_dir();
  std::filesystem::create_directory(d + "/real");
  test::spit(d + "/real/target.csv", "old");
  ::chmod((d + "/real/target.csv").c_str(), 0640);
  std::filesystem::create_symlink("real/target.csv", d + "/link.csv");
  write_output_text(d + "/link.csv", "new");
  EXPECT_TRUE(std::filesystem::is_symlink(d + "/link.csv"));
  EXPECT_EQ(test::slurp(d + "/real/target.csv"), "new");
  struct stat st {};
  ::stat((d + "/real/target.csv").c_str(), &st);
  EXPECT_EQ(st.st_mode & 0777, 0640u);  // a replaced file keeps its permissions
  // a dangling link: its target is created
  std::filesystem::create_symlink("real/new.csv", d + "/dangling.csv");
  write_output_text(d + "/dangling.csv", "created");
  EXPECT_EQ(test::slurp(d + "/real/new.csv"), "created");
  EXPECT_TRUE(std::filesystem::is_symlink(d + "/dangling.csv"));
  EXPECT_EQ(test::listing(d + "/real"), (std::vector<std::string>{"new.csv", "target.csv"}));
}

TEST(OutputFiles, AllOutputsAppearAtCommitAndNoneWhenAnythingThrows) {
  const std::string d = test::temp_dir();
  test::spit(d + "/b.json", "previous");
  {
    OutputFiles o({}, {{"--out", d + "/a.vtp"}, {"--summary", d + "/b.json"}});
    write_output_text(d + "/a.vtp", "A");
    write_output_text(d + "/b.json", "B");
    EXPECT_EQ(test::listing(d).size(), 3u);  // b.json and two temporaries
    EXPECT_EQ(test::slurp(d + "/b.json"), "previous");
    o.commit();
  }
  EXPECT_EQ(test::slurp(d + "/a.vtp"), "A");
  EXPECT_EQ(test::slurp(d + "/b.json"), "B");
  EXPECT_EQ(test::listing(d), (std::vector<std::string>{"a.vtp", "b.json"}));
  try {
    OutputFiles o({}, {{"--out", d + "/c.vtp"}, {"--summary", d + "/b.json"}});
    write_output_text(d + "/c.vtp", "C");
    write_output(d + "/b.json", [](const std::string& tmp) {
      test::spit(tmp, "half");
      throw InputError("writer failed");
    });
    o.commit();
    FAIL();
  } catch (const InputError&) {
  }
  EXPECT_EQ(test::listing(d), (std::vector<std::string>{"a.vtp", "b.json"}));
  EXPECT_EQ(test::slurp(d + "/b.json"), "B");
}

TEST(OutputFiles, TheTemporaryKeepsTheExtensionLastAndAnUndeclaredWriteIsABug) {
  const std::string d = test::temp_dir();
  OutputFiles o({}, {{"--out", d + "/map.nii.gz"}});
  std::string seen;
  write_output(d + "/map.nii.gz", [&](const std::string& tmp) { seen = tmp, test::spit(tmp, "x"); });
  EXPECT_EQ(seen.substr(seen.size() - 7), ".nii.gz");
  EXPECT_TRUE(contains(seen, "/map.tmp-" + std::to_string(::getpid()))) << seen;
  EXPECT_THROW(write_output_text(d + "/other.json", "x"), std::logic_error);
}

TEST(OutputFiles, DashIsStandardOutputOnlyWhereAllowed) {
  EXPECT_THROW(OutputFiles({}, {{"--out", "-"}}), InputError);
  testing::internal::CaptureStdout();
  {
    OutputFiles o({}, {{"--out", "-", true}});
    write_output_text("-", "to stdout\n");
    o.commit();
  }
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "to stdout\n");
  EXPECT_THROW(OutputFiles({}, {{"--out", "-", true}, {"--summary", "-", true}}), InputError);
}

TEST(OutputFiles, SigtermRemovesTheTemporaries) {
  const std::string d = test::temp_dir();
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    OutputFiles o({}, {{"--out", d + "/a.csv"}, {"--summary", d + "/b.json"}});
    write_output_text(d + "/a.csv", "A");
    write_output(d + "/b.json", [&](const std::string& tmp) {
      test::spit(tmp, "B");
      ::write(ready[1], "x", 1);
      for (;;) ::pause();  // killed here, with two temporaries on disk
    });
    ::_exit(0);
  }
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_EQ(test::listing(d).size(), 2u);
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);  // re-raised with the default action
  EXPECT_TRUE(test::listing(d).empty());
}

}  // namespace
}  // namespace cm

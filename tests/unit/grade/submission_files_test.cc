// A submission's files are read without following links, and what is not a plain file of its own
// is refused with the reason the student reads.
#include "grade/internal/submission_files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fiatlux::grade {
namespace {
namespace fs = std::filesystem;

struct TempDir {
  std::string path;
  TempDir() {
    std::string t = fs::temp_directory_path().string() + "/fiatlux-subfiles-test.XXXXXX";
    path = ::mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

void put(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string refusal(const std::string& root, const std::string& rel) {
  auto r = load_submission_file(root, rel, "fragment shader");
  return r ? std::string("loaded: ") + r->text : r.error().message;
}

TEST(SubmissionFiles, PlainFilesLoadUnderTheirOwnName) {
  TempDir t;
  fs::create_directories(t.path + "/s/src");
  put(t.path + "/s/shader.frag", "void main() {}\n");
  put(t.path + "/s/src/f.frag", "x\n");
  auto f = load_submission_file(t.path + "/s", "shader.frag", "fragment shader");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->path, "shader.frag");
  EXPECT_EQ(f->text, "void main() {}\n");
  EXPECT_EQ(refusal(t.path + "/s", "src/f.frag"), "loaded: x\n");
  // Two names inside the folder for one file: fine.
  ASSERT_EQ(::link((t.path + "/s/shader.frag").c_str(), (t.path + "/s/copy.frag").c_str()), 0);
  EXPECT_EQ(refusal(t.path + "/s", "shader.frag"), "loaded: void main() {}\n");
}

TEST(SubmissionFiles, LinksPipesAndOutsideHardLinksAreRefusedUnread) {
  TempDir t;
  fs::create_directories(t.path + "/s");
  fs::create_directories(t.path + "/other/dir");
  put(t.path + "/secret", "TOP SECRET\n");
  put(t.path + "/other/dir/f.frag", "theirs\n");
  fs::create_symlink(t.path + "/secret", t.path + "/s/shader.frag");
  EXPECT_EQ(refusal(t.path + "/s", "shader.frag"),
            "shader.frag is a symbolic link: submit the file itself");
  fs::create_symlink(t.path + "/other/dir", t.path + "/s/src");
  EXPECT_EQ(refusal(t.path + "/s", "src/f.frag"),
            "src is a symbolic link: submit the folder itself");
  fs::create_symlink(t.path + "/nowhere", t.path + "/s/dangling.frag");
  EXPECT_EQ(refusal(t.path + "/s", "dangling.frag"),
            "dangling.frag is a symbolic link: submit the file itself");
  ASSERT_EQ(::mkfifo((t.path + "/s/pipe.frag").c_str(), 0600), 0);
  EXPECT_EQ(refusal(t.path + "/s", "pipe.frag"),
            "pipe.frag is a FIFO (a named pipe), not a file: submit the file itself");
  ASSERT_EQ(::link((t.path + "/other/dir/f.frag").c_str(), (t.path + "/s/hard.frag").c_str()), 0);
  EXPECT_EQ(refusal(t.path + "/s", "hard.frag"),
            "hard.frag is a hard link to a file outside the submission (it has 2 names): submit a "
            "copy of the file itself");
  EXPECT_EQ(refusal(t.path + "/s", "../secret"),
            "the file name '../secret' does not name a file inside the submission");
  // The submission folder itself a link: refused too.
  fs::create_symlink(t.path + "/other", t.path + "/linked");
  EXPECT_EQ(refusal(t.path + "/linked", "dir/f.frag"),
            "the submission folder is a symbolic link: submit the folder itself");
  // Missing, a folder: the loader's own words, named as the spec names the file.
  EXPECT_EQ(refusal(t.path + "/s", "absent.frag"),
            "cannot read fragment shader 'absent.frag': No such file or directory");
  fs::create_directories(t.path + "/s/adir");
  EXPECT_EQ(refusal(t.path + "/s", "adir"), "fragment shader 'adir' is a directory, not a file");
  // The fingerprint's view: the reason, never the target's bytes.
  const auto id = identify_submission_file(t.path + "/s", "shader.frag", 1024);
  EXPECT_EQ(id.state, "refused: shader.frag is a symbolic link: submit the file itself");
  EXPECT_EQ(id.bytes, "");
}

TEST(SubmissionFiles, TheLoadersChecksApplyWithTheSubmissionsName) {
  TempDir t;
  put(t.path + "/empty.frag", "");
  auto e = load_submission_file(t.path, "empty.frag", "fragment shader");
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().message, "fragment shader 'empty.frag' is empty");
  EXPECT_EQ(e.error().where.file, "empty.frag");
  put(t.path + "/nul.frag", std::string("a\0b", 3));
  auto n = load_submission_file(t.path, "nul.frag", "fragment shader");
  ASSERT_FALSE(n);
  EXPECT_EQ(n.error().where.file, "nul.frag");
  EXPECT_EQ(n.error().where.line, 1);
}

}  // namespace
}  // namespace fiatlux::grade

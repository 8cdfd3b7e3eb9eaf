#include "grade/internal/files.h"
#include "report/atomic_write.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "grade/internal/submissions.h"

namespace fiatlux::grade {
namespace {
namespace fs = std::filesystem;

struct TempDir {
  std::string path;
  TempDir() {
    std::string t = fs::temp_directory_path().string() + "/fiatlux-grade-test.XXXXXX";
    path = ::mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

size_t entries(const std::string& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(Files, WriteAtomicReplacesWholeAndLeavesNoTemporary) {
  TempDir t;
  const std::string p = t.path + "/report.json";
  ASSERT_TRUE(report::write_file_atomic(p, "first", ErrorKind::Internal));
  ASSERT_TRUE(report::write_file_atomic(p, "second, longer", ErrorKind::Internal));
  EXPECT_EQ(read_whole(p).value_or(""), "second, longer");
  EXPECT_EQ(entries(t.path), 1u);
}

TEST(Files, WriteAtomicIntoAMissingFolderFails) {
  TempDir t;
  EXPECT_FALSE(report::write_file_atomic(t.path + "/no/such/file", "x", ErrorKind::Internal));
}

TEST(Files, StaleTemporariesAreRemovedAndNothingElse) {
  TempDir t;
  ASSERT_TRUE(report::write_file_atomic(t.path + "/keep.txt", "k", ErrorKind::Internal));
  ASSERT_TRUE(report::write_file_atomic(t.path + "/.fiatlux-tmp.report.json.123", "half",
                                        ErrorKind::Internal));
  remove_stale_temporaries(t.path);
  EXPECT_TRUE(fs::exists(t.path + "/keep.txt"));
  EXPECT_EQ(entries(t.path), 1u);
}

TEST(Files, Fnv1aMatchesTheReferenceVectors) {
  EXPECT_EQ(hex64(fnv1a64("")), "cbf29ce484222325");
  EXPECT_EQ(hex64(fnv1a64("a")), "af63dc4c8601ec8c");
  EXPECT_EQ(hex64(fnv1a64("foobar")), "85944171f73967e8");
}

TEST(Submissions, ShardSyntax) {
  Shard s;
  EXPECT_TRUE(parse_shard("0/1", s));
  EXPECT_TRUE(parse_shard("3/4", s));
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 4);
  for (const char* bad : {"", "4/4", "1", "/2", "1/", "-1/2", "a/b", "1/0", "1/2/3"})
    EXPECT_FALSE(parse_shard(bad, s)) << bad;
}

TEST(Submissions, ShardsPartitionTheClassStably) {
  std::vector<Submission> all;
  for (int i = 0; i < 200; ++i) all.push_back({"student" + std::to_string(i), "/x"});
  size_t total = 0;
  for (int i = 0; i < 3; ++i) {
    auto part = select_shard(all, {i, 3});
    EXPECT_GT(part.size(), 40u);  // roughly balanced
    total += part.size();
    for (const auto& s : part) EXPECT_EQ(shard_of(s.name, 3), i);
  }
  EXPECT_EQ(total, all.size());
  // Stable across machines and releases: the value is FNV-1a of the name, not std::hash.
  EXPECT_EQ(shard_of("alice", 7), static_cast<int>(fnv1a64("alice") % 7));
  EXPECT_EQ(shard_of("anyone", 1), 0);
}

TEST(Submissions, ListsFoldersSortedLeavingOutFilesDotsAndTheOutput) {
  TempDir t;
  for (const char* d : {"zoe", "adam", ".git", "out", "mia"})
    fs::create_directories(t.path + "/" + d);
  ASSERT_TRUE(report::write_file_atomic(t.path + "/notes.txt", "x", ErrorKind::Internal));
  std::vector<NotGraded> skipped;
  auto subs = list_submissions(t.path, t.path + "/out", skipped);
  ASSERT_EQ(subs.size(), 3u);
  EXPECT_EQ(subs[0].name, "adam");
  EXPECT_EQ(subs[1].name, "mia");
  EXPECT_EQ(subs[2].name, "zoe");
  ASSERT_EQ(skipped.size(), 2u);  // every entry but the output is accounted for
  EXPECT_EQ(skipped[0].name, ".git");
  EXPECT_NE(skipped[0].reason.find("hidden"), std::string::npos);
  EXPECT_EQ(skipped[1].name, "notes.txt");
  EXPECT_NE(skipped[1].reason.find("a file, not a folder"), std::string::npos);
  EXPECT_TRUE(fs::path(subs[0].dir).is_absolute());
}

TEST(Submissions, FingerprintFollowsTheShadersAndTheSpec) {
  TempDir t;
  Submission s{"a", t.path};
  const auto none = inputs_fingerprint("spec", s, "shader.vert", "shader.frag");
  ASSERT_TRUE(
      report::write_file_atomic(t.path + "/shader.frag", "void main() {}", ErrorKind::Internal));
  const auto one = inputs_fingerprint("spec", s, "shader.vert", "shader.frag");
  EXPECT_NE(none, one);
  EXPECT_EQ(one, inputs_fingerprint("spec", s, "shader.vert", "shader.frag"));
  EXPECT_NE(one, inputs_fingerprint("spec v2", s, "shader.vert", "shader.frag"));
  ASSERT_TRUE(
      report::write_file_atomic(t.path + "/shader.frag", "void main() { }", ErrorKind::Internal));
  EXPECT_NE(one, inputs_fingerprint("spec", s, "shader.vert", "shader.frag"));
}

TEST(Submissions, SafeNames) {
  EXPECT_TRUE(safe_name("alice_01"));
  EXPECT_TRUE(safe_name("Zoë Müller"));
  EXPECT_TRUE(safe_name("tab\there, new\nline"));  // graded; names.h says how it is written
  EXPECT_TRUE(safe_name(std::string(255, 'x')));
  EXPECT_FALSE(safe_name(std::string(256, 'x')));
  for (const char* bad : {"", ".", "..", ".hidden", "a/b", "summary.json", "summary.csv"})
    EXPECT_FALSE(safe_name(bad)) << bad;
}

}  // namespace
}  // namespace fiatlux::grade

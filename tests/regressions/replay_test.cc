// Replays every input a fuzz target once crashed on through the entry point it crashed (the same
// functions the libFuzzer executables call, fuzz/targets/): tests/regressions/<target>/<file>.
// Inputs under tests/regressions/glslang/ crash glslang itself (docs/FUZZING.md): they are run in a
// child process, so the test checks that fiatlux's process survives them and reports whether the
// library still crashes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

#include "fuzz_input.h"
#include "lint/lint.h"
#include "report/lint_report.h"

namespace fiatlux::fuzz {
namespace {

namespace fs = std::filesystem;
using Entry = std::function<int(const std::uint8_t*, std::size_t)>;

const std::map<std::string, Entry>& entries() {
  static const std::map<std::string, Entry> m = {
      {"spec", spec_one}, {"lint", lint_one}, {"hostlint", hostlint_one}, {"report", report_one}};
  return m;
}

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(FIATLUX_SOURCE_DIR) / "tests/regressions" / target;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string()[0] != '.') out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int replay(const Entry& entry, const std::string& bytes) {
  return entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

TEST(Regressions, EveryCrashingInputNowRunsCleanly) {
  int replayed = 0;
  for (const auto& [target, entry] : entries()) {
    for (const auto& p : inputs(target)) {
      SCOPED_TRACE(p.string());
      EXPECT_EQ(replay(entry, bytes_of(p)), 0);
      ++replayed;
    }
  }
  std::printf("replayed %d regression inputs\n", replayed);
}

TEST(Regressions, TheSeedCorporaRunCleanly) {
  // A smoke test of the entry points themselves on inputs they must accept.
  EXPECT_EQ(replay(spec_one, bytes_of(fs::path(FIATLUX_SOURCE_DIR) / "specs/cse167.json")), 0);
  const fs::path ref = fs::path(FIATLUX_SOURCE_DIR) / "shaders/reference";
  const std::string pair =
      bytes_of(ref / "shader.vert") + std::string(1, '\0') + bytes_of(ref / "shader.frag");
  EXPECT_EQ(replay(lint_one, pair), 0);
  EXPECT_EQ(replay(hostlint_one, "int main() { glGetUniformLocation(p, \"eye\"); }\n"), 0);
  EXPECT_EQ(replay(report_one, std::string(256, '\x07')), 0);
  EXPECT_EQ(replay(report_one, ""), 0);
}

// Found by fuzz_spec: nlohmann throws out_of_range (not parse_error) for a number beyond a double,
// which parse_spec did not catch: std::terminate. Now an input error at the number.
TEST(Regressions, SpecNumberBeyondADoubleIsAnInputError) {
  auto s = spec::parse_spec("big.json", "{\"spec_version\": 1,\n \"tolerance\": -1e309}");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::Input);
  EXPECT_EQ(s.error().message, "number '-1e309' is out of range (beyond a double)");
  EXPECT_EQ(s.error().where.str(), "big.json:2:15");
}

// Found by fuzz_lint: glslang quotes one byte of a multi-byte character in its message, so the
// diagnostic was not UTF-8 and lint_json(...).dump() threw (`fiatlux lint --format json`: exit 3).
TEST(Regressions, GlslangMessagesAreKeptUtf8) {
  const SourceFile v{"u.vert", "#version 330 core\nuniform \xdd\x92 x;\nvoid main() {}\n"};
  const SourceFile f{"u.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"};
  auto r = lint::run_lint(default_spec(), v, f);
  ASSERT_GT(r.errors(), 0);
  for (const auto& d : r.diagnostics.items())
    EXPECT_EQ(first_invalid_utf8(d.message), std::string::npos) << d.message;
  EXPECT_NO_THROW((void)report::lint_json(r.diagnostics).dump(2));
}

// glslang's own crashes, contained: each input in a child process, as `fiatlux grade` runs each
// submission. The parent must survive; the child's fate is printed, not asserted, so that a fixed
// glslang shows up here as "clean" without failing the suite.
TEST(Regressions, GlslangCrashesStayInTheirProcess) {
  for (const auto& p : inputs("glslang")) {
    const std::string bytes = bytes_of(p);
    std::fflush(nullptr);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) _exit(replay(lint_one, bytes));
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    std::printf("%s: %s\n", p.filename().c_str(),
                WIFEXITED(status) && WEXITSTATUS(status) == 0 ? "clean (glslang fixed?)"
                                                              : "crashes glslang (contained)");
  }
}

}  // namespace
}  // namespace fiatlux::fuzz

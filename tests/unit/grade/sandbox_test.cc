// The sandbox and the scheduler with /bin/sh as the child: pipes, descriptors, process groups,
// rlimits, the wall-clock kill, crashes, parallelism.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "grade/internal/outcome.h"
#include "grade/internal/scheduler.h"

namespace fiatlux::grade {
namespace {
namespace fs = std::filesystem;

struct Ended {
  ChildEnd end;
  double wall_s = 0;
};

std::map<std::string, Ended> run_sh(const std::vector<std::pair<std::string, std::string>>& scripts,
                                    double timeout_s = 5, int jobs = 1, Limits limits = {}) {
  std::string root = fs::temp_directory_path().string() + "/fiatlux-sandbox-test.XXXXXX";
  EXPECT_NE(::mkdtemp(root.data()), nullptr);
  SchedulerConfig cfg;
  cfg.exe = "/bin/sh";
  cfg.env = environment_with({"FIATLUX_TEST_VAR=set"});
  cfg.temp_root = root;
  cfg.limits = limits;
  cfg.timeout_s = timeout_s;
  cfg.jobs = jobs;
  std::vector<Job> jobs_list;
  for (const auto& [name, script] : scripts) jobs_list.push_back({name, {"sh", "-c", script}});
  std::map<std::string, Ended> out;
  EXPECT_TRUE(run_jobs(
      cfg, jobs_list,
      [&](const Job& j, const ChildEnd& e, double w) {
        out[j.name] = {e, w};
      },
      nullptr, 1.0));
  EXPECT_TRUE(fs::is_empty(root)) << "each child's folder is removed";
  fs::remove_all(root);
  return out;
}

std::string proc_state(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return "gone";
  auto close = line.rfind(')');
  return close == std::string::npos ? "?" : line.substr(close + 2, 1);
}

TEST(Sandbox, OutputExitStatusEnvironmentAndFolder) {
  auto r =
      run_sh({{"a", "echo hello; echo oops >&2; echo \"$FIATLUX_TEST_VAR $TMPDIR\"; pwd; exit 3"}});
  const auto& e = r["a"].end;
  std::istringstream lines(e.out);
  std::string hello, env, pwd;
  std::getline(lines, hello);
  std::getline(lines, env);
  std::getline(lines, pwd);
  EXPECT_EQ(hello, "hello");
  EXPECT_EQ(env, "set " + pwd) << "TMPDIR is the child's own folder, also its working folder";
  EXPECT_EQ(e.stderr_tail, "oops\n");
  ASSERT_TRUE(WIFEXITED(e.wait_status));
  EXPECT_EQ(WEXITSTATUS(e.wait_status), 3);
  EXPECT_FALSE(e.timed_out);
}

TEST(Sandbox, InheritsNoDescriptorsBeyondTheThreeStandardOnes) {
  const std::string marker = fs::temp_directory_path().string() + "/fiatlux-leak-marker";
  const int leaked = ::open(marker.c_str(), O_RDWR | O_CREAT, 0600);  // no O_CLOEXEC
  ASSERT_GE(leaked, 3);
  // The glob itself holds the folder open while it lists it: print where each descriptor leads.
  auto r = run_sh({{"fds", "for f in /proc/$$/fd/*; do echo ${f##*/} $(readlink $f); done"}});
  ::close(leaked);
  fs::remove(marker);
  const auto& out = r["fds"].end.out;
  EXPECT_EQ(out.find("fiatlux-leak-marker"), std::string::npos) << out;
  EXPECT_EQ(out.rfind("0 /dev/null\n1 pipe:", 0), 0u) << out;
  EXPECT_NE(out.find("\n2 /"), std::string::npos) << out;
  for (const char* fd : {"\n4 ", "\n5 ", "\n6 "}) EXPECT_EQ(out.find(fd), std::string::npos) << out;
}

TEST(Sandbox, OwnProcessGroupAndLimits) {
  Limits lim;
  lim.memory_mb = 1024;
  lim.cpu_s = 7;
  lim.file_mb = 8;
  auto r = run_sh({{"lim",
                    "read -r s < /proc/$$/stat; set -- $s; echo $1 $5; ulimit -c; ulimit -v; "
                    "ulimit -t; ulimit -f"}},
                  5, 1, lim);
  std::istringstream in(r["lim"].end.out);
  std::string pid, pgid, core, as, cpu, fsize;
  in >> pid >> pgid >> core >> as >> cpu >> fsize;
  EXPECT_EQ(pid, pgid) << "the child leads its own process group";
  EXPECT_EQ(core, "0");
  EXPECT_EQ(as, std::to_string(1024 * 1024));  // KiB
  EXPECT_EQ(cpu, "7");
  EXPECT_EQ(fsize, std::to_string(8 * 1024 * 2));  // 512-byte blocks
}

TEST(Sandbox, TheDeadlineKillsTheWholeGroup) {
  const auto t0 = std::chrono::steady_clock::now();
  auto r = run_sh({{"hang", "sleep 60 & echo $!; sleep 60"}}, 0.5);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& e = r["hang"].end;
  EXPECT_TRUE(e.timed_out);
  EXPECT_LT(s, 3.0);
  ASSERT_TRUE(WIFSIGNALED(e.wait_status));
  EXPECT_EQ(WTERMSIG(e.wait_status), SIGKILL);
  const pid_t grandchild = static_cast<pid_t>(std::stol(e.out));
  for (int i = 0; i < 100 && proc_state(grandchild) != "gone" && proc_state(grandchild) != "Z"; ++i)
    ::usleep(10000);
  const std::string st = proc_state(grandchild);
  EXPECT_TRUE(st == "gone" || st == "Z") << "the background sleep survived: " << st;
  GradeSettings gs;
  gs.timeout_s = 0.1;
  gs.wall_limit_s = 0.5;
  EXPECT_EQ(failure_reason(e, parse_records(e.out), gs).reason,
            "fiatlux's own work on this submission ran past its 0.5 s safety limit (not the "
            "student's doing: the shader's draws stayed within the 0.1 s limit)");
}

TEST(Sandbox, ACrashIsTheChildsResult) {
  auto r = run_sh({{"segv", "kill -SEGV $$"}, {"ok", "echo fine"}});
  const auto& e = r["segv"].end;
  ASSERT_TRUE(WIFSIGNALED(e.wait_status));
  EXPECT_EQ(WTERMSIG(e.wait_status), SIGSEGV);
  EXPECT_EQ(failure_reason(e, parse_records(e.out), {}).reason, "the compiler crashed (SIGSEGV)");
  EXPECT_EQ(r["ok"].end.out, "fine\n") << "the next job runs";
}

TEST(Sandbox, JobsRunInParallel) {
  const auto t0 = std::chrono::steady_clock::now();
  auto r = run_sh({{"a", "sleep 0.6"}, {"b", "sleep 0.6"}, {"c", "sleep 0.6"}, {"d", "sleep 0.6"}},
                  5, 4);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.size(), 4u);
  EXPECT_LT(s, 2.0);
}

TEST(Sandbox, TooMuchOutputIsStopped) {
  std::string root = fs::temp_directory_path().string() + "/fiatlux-sandbox-test.XXXXXX";
  ASSERT_NE(::mkdtemp(root.data()), nullptr);
  SchedulerConfig cfg;
  cfg.exe = "/bin/sh";
  cfg.env = environment_with({});
  cfg.temp_root = root;
  cfg.max_output = 1 << 16;
  ChildEnd end;
  ASSERT_TRUE(run_jobs(
      cfg, {{"spam", {"sh", "-c", "yes spam"}}},
      [&](const Job&, const ChildEnd& e, double) { end = e; }, nullptr, 1.0));
  fs::remove_all(root);
  EXPECT_TRUE(end.output_overflow);
  EXPECT_LE(end.out.size(), 1u << 16);
  EXPECT_EQ(failure_reason(end, parse_records(end.out), {}).reason, "wrote too much output");
}

TEST(Sandbox, SignalNames) {
  EXPECT_EQ(signal_name(SIGSEGV), "SIGSEGV");
  EXPECT_EQ(signal_name(SIGABRT), "SIGABRT");
  EXPECT_EQ(signal_name(63), "signal 63");
}

}  // namespace
}  // namespace fiatlux::grade

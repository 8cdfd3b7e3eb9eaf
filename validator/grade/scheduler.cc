#include "grade/internal/scheduler.h"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>

#include "grade/internal/files.h"

namespace fiatlux::grade {
namespace {

using Clock = std::chrono::steady_clock;
volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_stop_signal(int sig) { g_stop = sig; }

struct Running {
  size_t job = 0;
  ChildProcess proc;
  std::string dir;
  ChildEnd end;
  bool eof = false;
  Clock::time_point start, deadline;
};

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Reads what the pipe holds now; sets eof when every writer is gone.
void drain(Running& r, size_t max_output) {
  char buf[1 << 16];
  while (!r.eof) {
    const ssize_t n = ::read(r.proc.out_fd, buf, sizeof buf);
    if (n > 0) {
      if (r.end.out.size() + static_cast<size_t>(n) > max_output) {
        r.end.output_overflow = true;
        kill_group(r.proc.pid);
      } else {
        r.end.out.append(buf, static_cast<size_t>(n));
      }
      continue;
    }
    if (n == 0) r.eof = true;
    if (n < 0 && errno == EINTR) continue;
    break;  // EAGAIN: nothing more for now
  }
}

std::string tail_of(const std::string& path) {
  auto text = read_whole(path, 1u << 20).value_or("");
  return text.size() > 4096 ? text.substr(text.size() - 4096) : text;
}

// The child has exited (a zombie still holding its pid): kill what is left of its group while the
// group id cannot be reused, then reap it.
void reap(Running& r, size_t max_output) {
  kill_group(r.proc.pid);
  int status = 0;
  rusage ru{};
  while (::wait4(r.proc.pid, &status, 0, &ru) < 0 && errno == EINTR) {
  }
  r.end.wait_status = status;
  r.end.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
  drain(r, max_output);
  ::close(r.proc.out_fd);
  r.end.stderr_tail = tail_of(r.dir + "/stderr");
  remove_tree(r.dir);
}

bool exited(pid_t pid) {
  siginfo_t info{};
  if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0)
    return errno == ECHILD;
  return info.si_pid == pid;
}

}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: poll returns EINTR
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ign, nullptr);
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  ::sigaction(SIGCHLD, &dfl, nullptr);  // an inherited SIG_IGN would reap children for us
}

int stop_signal() { return g_stop; }

bool run_jobs(const SchedulerConfig& cfg, const std::vector<Job>& jobs, const OnDone& on_done,
              const std::function<void()>& tick, double tick_s) {
  std::vector<Running> running;
  size_t next = 0, serial = 0;
  auto last_tick = Clock::now();
  const auto timeout =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(cfg.timeout_s));
  while ((next < jobs.size() || !running.empty()) && !g_stop) {
    while (running.size() < static_cast<size_t>(std::max(1, cfg.jobs)) && next < jobs.size()) {
      Running r;
      r.job = next++;
      r.dir = cfg.temp_root + "/" + std::to_string(serial++);
      ::mkdir(r.dir.c_str(), 0700);
      SpawnRequest rq{cfg.exe, jobs[r.job].argv, cfg.env, r.dir, r.dir + "/stderr", cfg.limits};
      rq.env.push_back("TMPDIR=" + r.dir);
      rq.env.push_back("XDG_CACHE_HOME=" + r.dir);
      r.start = Clock::now();
      r.deadline = r.start + timeout;
      auto child = spawn(rq);
      if (!child) {
        r.end.spawn_error = child.error().message;
        remove_tree(r.dir);
        on_done(jobs[r.job], r.end, 0.0);
        continue;
      }
      r.proc = *child;
      running.push_back(std::move(r));
    }
    std::vector<pollfd> fds;
    for (const auto& r : running)
      if (!r.eof) fds.push_back({r.proc.out_fd, POLLIN, 0});
    auto wait = std::chrono::milliseconds(50);
    for (const auto& r : running)
      if (!r.end.timed_out)
        wait = std::min(wait, std::max(std::chrono::milliseconds(0),
                                       std::chrono::duration_cast<std::chrono::milliseconds>(
                                           r.deadline - Clock::now()) +
                                           std::chrono::milliseconds(1)));
    if (fds.empty()) {
      ::usleep(static_cast<useconds_t>(wait.count() * 1000));
    } else {
      ::poll(fds.data(), fds.size(), static_cast<int>(wait.count()));
    }
    for (size_t i = 0; i < running.size();) {
      Running& r = running[i];
      drain(r, cfg.max_output);
      r.end.peak_as_kb = std::max(r.end.peak_as_kb, address_space_kb(r.proc.pid));
      if (!r.end.timed_out && Clock::now() >= r.deadline) {
        r.end.timed_out = true;
        kill_group(r.proc.pid);
      }
      if (!exited(r.proc.pid)) {
        ++i;
        continue;
      }
      reap(r, cfg.max_output);
      on_done(jobs[r.job], r.end, seconds_since(r.start));
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
    }
    if (tick && seconds_since(last_tick) >= tick_s) {
      tick();
      last_tick = Clock::now();
    }
  }
  if (!g_stop) return true;
  for (auto& r : running) {  // stopped: kill, reap, report nothing
    r.end.interrupted = true;
    reap(r, cfg.max_output);
  }
  return false;
}

}  // namespace fiatlux::grade

#include "grade/sandbox.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "common/exit_code.h"

extern char** environ;

namespace fiatlux::grade {
namespace {

void set_limit(int resource, rlim_t soft, rlim_t hard) {
  rlimit r{soft, hard};
  ::setrlimit(resource, &r);
}

// Runs in the forked child: only async-signal-safe calls until execve.
[[noreturn]] void exec_child(const SpawnRequest& rq, char* const* argv, char* const* envp,
                             int devnull, int out_w, int err_fd, pid_t parent) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(kExitCannotStart);  // the parent died before prctl
  // Default dispositions and an empty mask (the grader ignores SIGPIPE, handles SIGINT/SIGTERM).
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  for (int sig : {SIGPIPE, SIGINT, SIGTERM, SIGCHLD, SIGXCPU, SIGXFSZ})
    ::sigaction(sig, &dfl, nullptr);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  if (::dup2(devnull, 0) < 0 || ::dup2(out_w, 1) < 0 || ::dup2(err_fd, 2) < 0)
    ::_exit(kExitCannotStart);
  if (::close_range(3, ~0u, 0) != 0) {
    for (int fd = 3; fd < 65536; ++fd) ::close(fd);
  }
  set_limit(RLIMIT_CORE, 0, 0);
  const auto mib = static_cast<rlim_t>(1) << 20;
  if (rq.limits.memory_mb > 0) {
    const rlim_t as = static_cast<rlim_t>(rq.limits.memory_mb) * mib;
    set_limit(RLIMIT_AS, as, as);
  }
  if (rq.limits.cpu_s > 0) {
    const auto cpu = static_cast<rlim_t>(rq.limits.cpu_s);
    set_limit(RLIMIT_CPU, cpu, cpu + 1);
  }
  if (rq.limits.file_mb > 0) {
    const rlim_t fsz = static_cast<rlim_t>(rq.limits.file_mb) * mib;
    set_limit(RLIMIT_FSIZE, fsz, fsz);
  }
  if (!rq.cwd.empty() && ::chdir(rq.cwd.c_str()) != 0) ::_exit(kExitCannotStart);
  ::execve(rq.exe.c_str(), argv, envp);
  ::_exit(kExitCannotStart);
}

std::vector<char*> c_strings(const std::vector<std::string>& v) {
  std::vector<char*> out;
  out.reserve(v.size() + 1);
  for (const auto& s : v) out.push_back(const_cast<char*>(s.c_str()));
  out.push_back(nullptr);
  return out;
}

Error sys_error(const std::string& what) {
  return make_error(ErrorKind::Internal, what + ": " + std::strerror(errno));
}

}  // namespace

Expected<ChildProcess> spawn(const SpawnRequest& rq) {
  auto argv = c_strings(rq.argv);
  auto envp = c_strings(rq.env);
  int pipefd[2];
  if (::pipe2(pipefd, O_CLOEXEC) != 0) return sys_error("cannot create a pipe");
  const int devnull = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const int err_fd = ::open(rq.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (devnull < 0 || err_fd < 0) {
    Error e = sys_error("cannot open the child's stdin or stderr");
    for (int fd : {pipefd[0], pipefd[1], devnull, err_fd})
      if (fd >= 0) ::close(fd);
    return e;
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) exec_child(rq, argv.data(), envp.data(), devnull, pipefd[1], err_fd, parent);
  const int fork_errno = errno;
  ::close(pipefd[1]);
  ::close(devnull);
  ::close(err_fd);
  if (pid < 0) {
    ::close(pipefd[0]);
    errno = fork_errno;
    return sys_error("cannot fork");
  }
  ::setpgid(pid, pid);  // also here, so that a kill right away reaches the group
  ::fcntl(pipefd[0], F_SETFL, ::fcntl(pipefd[0], F_GETFL) | O_NONBLOCK);
  return ChildProcess{pid, pipefd[0]};
}

void kill_group(pid_t pgid) {
  if (pgid > 0) ::killpg(pgid, SIGKILL);
}

std::vector<std::string> environment_with(const std::vector<std::string>& overrides) {
  std::vector<std::string> out;
  auto key = [](const std::string& kv) { return kv.substr(0, kv.find('=')); };
  for (char** e = environ; e && *e; ++e) {
    std::string kv = *e;
    bool replaced = false;
    for (const auto& o : overrides) replaced = replaced || key(o) == key(kv);
    if (!replaced) out.push_back(std::move(kv));
  }
  out.insert(out.end(), overrides.begin(), overrides.end());
  return out;
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGXCPU: return "SIGXCPU";
    case SIGXFSZ: return "SIGXFSZ";
    case SIGTRAP: return "SIGTRAP";
    case SIGSYS: return "SIGSYS";
    case SIGPIPE: return "SIGPIPE";
    default: return "signal " + std::to_string(sig);
  }
}

long address_space_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/statm");
  long pages = -1;
  if (!(in >> pages)) return -1;
  return pages * (::sysconf(_SC_PAGESIZE) / 1024);
}

}  // namespace fiatlux::grade

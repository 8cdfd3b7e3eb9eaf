#include "grade/internal/alloc_watch.h"

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstddef>
#include <cstring>
#include <initializer_list>

#include "common/exit_code.h"

namespace {
volatile std::sig_atomic_t g_watching = 0;  // set by install_crash_handlers: the grade-one child
volatile std::sig_atomic_t g_failed = 0;
const char* g_line = nullptr;
int g_exit = fiatlux::kExitOutOfMemory;
}  // namespace

namespace fiatlux::grade {
namespace {

extern "C" void on_fatal_signal(int) {
  if (g_failed && g_line) {
    const size_t n = std::strlen(g_line);
    if (::write(1, g_line, n) < 0) {
    }
    ::_exit(g_exit);
  }
  // SA_RESETHAND restored the default action: the fault recurs (or abort re-raises) and kills us.
}

}  // namespace

bool allocation_failed() { return g_failed != 0; }

void note_allocation_failure() {
  if (g_watching) g_failed = 1;
}

void install_crash_handlers(const char* oom_line, int oom_exit) {
  g_line = oom_line;
  g_exit = oom_exit;
  g_watching = 1;
  static char alt_stack[64 * 1024];
  stack_t ss{};
  ss.ss_sp = alt_stack;
  ss.ss_size = sizeof alt_stack;
  ::sigaltstack(&ss, nullptr);
  struct sigaction sa {};
  sa.sa_handler = on_fatal_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_ONSTACK | SA_RESETHAND;
  for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) ::sigaction(sig, &sa, nullptr);
}

}  // namespace fiatlux::grade

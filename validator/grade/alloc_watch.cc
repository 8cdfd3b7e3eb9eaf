#include "grade/alloc_watch.h"

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstddef>
#include <cstring>
#include <initializer_list>

#include "common/exit_code.h"

namespace {
volatile std::sig_atomic_t g_failed = 0;
const char* g_line = nullptr;
int g_exit = fiatlux::kExitOutOfMemory;
}  // namespace

#if !FIATLUX_GRADE_ASAN
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* p, size_t size);
}

extern "C" void* malloc(size_t size) noexcept {
  void* p = __libc_malloc(size);
  if (!p && size) g_failed = 1;
  return p;
}

extern "C" void* calloc(size_t n, size_t size) noexcept {
  void* p = __libc_calloc(n, size);
  if (!p && n && size) g_failed = 1;
  return p;
}

extern "C" void* realloc(void* ptr, size_t size) noexcept {
  void* p = __libc_realloc(ptr, size);
  if (!p && size) g_failed = 1;
  return p;
}
#endif  // !FIATLUX_GRADE_ASAN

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

void install_crash_handlers(const char* oom_line, int oom_exit) {
  g_line = oom_line;
  g_exit = oom_exit;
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

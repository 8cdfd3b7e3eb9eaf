#include "grade/internal/progress.h"

#include <cstdio>
#include <iostream>

#include "common/strings.h"

namespace fiatlux::grade {

Progress::Progress(int total, int already, bool tty, bool quiet)
    : total_(total),
      already_(already),
      tty_(tty),
      quiet_(quiet),
      start_(std::chrono::steady_clock::now()) {
  if (quiet_) return;
  std::cerr << "grade: " << total_ << " submissions, " << already_ << " already graded, "
            << (total_ - already_) << " to grade\n";
  if (tty_) draw();
}

std::string Progress::eta() const {
  const int left = total_ - already_ - done_;
  if (done_ == 0 || left <= 0) return "--";
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const long s = static_cast<long>(elapsed / done_ * left + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}

void Progress::draw() {
  const int have = already_ + done_;
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? have * kWidth / total_ : kWidth;
  std::string bar(static_cast<size_t>(filled), '#');
  bar += std::string(static_cast<size_t>(kWidth - filled), '.');
  std::cerr << "\r\033[K[" << bar << "] " << have << "/" << total_ << "  " << fails_ << " fail, "
            << errors_ << " error  ETA " << eta() << std::flush;
}

void Progress::finished(const std::string& name, const std::string& verdict, double score,
                        double max, const std::string& error, double seconds) {
  ++done_;
  if (verdict == "error") ++errors_;
  if (verdict == "fail") ++fails_;
  if (quiet_) return;
  if (tty_) {
    if (verdict == "error") message(name + ": error: " + error);  // redraws the bar below the line
    else draw();
    return;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, " %g/%g (%.1f s)", score, max, seconds);
  std::cerr << "grade: [" << (already_ + done_) << "/" << total_ << "] "
            << visible_text(name, false) << ": "
            << (verdict == "error" ? "error: " + visible_text(error, false) : verdict) << buf
            << "\n";
}

void Progress::message(const std::string& line) {
  if (quiet_) return;
  if (tty_) std::cerr << "\r\033[K";
  std::cerr << "grade: " << visible_text(line) << "\n";
  if (tty_) draw();
}

void Progress::done() {
  if (quiet_) return;
  if (tty_) std::cerr << "\n";
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char buf[48];
  std::snprintf(buf, sizeof buf, " in %.1f s", elapsed);
  std::cerr << "grade: " << done_ << " graded in this run (" << fails_ << " fail, " << errors_
            << " error)" << buf << "\n";
}

}  // namespace fiatlux::grade

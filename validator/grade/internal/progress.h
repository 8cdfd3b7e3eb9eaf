// Progress on stderr: a redrawn bar on a terminal (done/total, failures so far, ETA), one plain
// line per finished submission otherwise (logs, CI, Slurm).
#pragma once

#include <chrono>
#include <string>

namespace fiatlux::grade {

class Progress {
 public:
  // `total` the selected submissions, `already` those with a result from an earlier run.
  Progress(int total, int already, bool tty, bool quiet);
  void finished(const std::string& name, const std::string& verdict, double score, double max,
                const std::string& error, double seconds);
  void message(const std::string& line);  // a line that does not break the bar
  void done();

 private:
  void draw();
  std::string eta() const;

  int total_, already_, done_ = 0, errors_ = 0, fails_ = 0;
  bool tty_, quiet_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace fiatlux::grade

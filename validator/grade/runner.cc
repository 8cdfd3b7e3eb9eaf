// `fiatlux grade`: select, skip what is done, grade the rest in children, write each result
// atomically as it ends, keep the summary current.
#include <sched.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <cstring>
#include <memory>
#include <optional>
#include <set>

#include "grade/internal/alloc_watch.h"
#include "check/check.h"
#include "grade/internal/files.h"
#include "report/atomic_write.h"
#include "grade/grade.h"
#include "grade/internal/json_get.h"
#include "grade/internal/lock.h"
#include "grade/internal/names.h"
#include "grade/internal/outcome.h"
#include "grade/internal/progress.h"
#include "grade/result.h"
#include "grade/internal/scheduler.h"
#include "grade/internal/submissions.h"
#include "grade/internal/submission_files.h"
#include "grade/internal/summary.h"
#include "common/strings.h"
#include "spec/scenes.h"
#include "spec/spec.h"

namespace fiatlux::grade {
namespace {
namespace fs = std::filesystem;

int usage(const std::string& message) {
  std::cerr << "fiatlux grade: error: " << visible_text(message) << "\n";
  return kExitUsage;
}

int internal(const Error& e) {
  std::cerr << "fiatlux grade: error: " << visible_text(e.message) << "\n";
  if (!e.hint.empty()) std::cerr << "  hint: " << visible_text(e.hint) << "\n";
  return kExitInternal;
}

// report.json's text: names.h's form for the name, and never an exception for a stray byte.
std::string report_text(const nlohmann::json& report) {
  return report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void put_submission(nlohmann::json& report, const std::string& name) {
  bool escaped = false;
  report["submission"] = json_name(name, &escaped);
  if (escaped) report["submission_escaped"] = true;
  else report.erase("submission_escaped");
}

// A result counts as complete when report.json (written last) is whole, belongs to these inputs
// (same spec text, same shader bytes) and every requested format's file is there.
bool complete(const std::string& dir, const std::string& name, const std::string& fingerprint,
              const GradeOptions& o, nlohmann::json& report) {
  auto text = read_whole(dir + "/report.json");
  if (!text) return false;
  report = nlohmann::json::parse(*text, nullptr, false);
  if (!report.is_object() || get_string(report, "submission") != json_name(name) ||
      get_string(report, "inputs") != fingerprint)
    return false;
  if (o.retry_errors && get_string(report, "verdict") == check::verdict_name(check::Verdict::Error))
    return false;
  for (const auto& f : o.formats)
    if (!fs::exists(dir + "/" + format_file(f))) return false;
  return true;
}

std::vector<std::string> child_argv(const GradeOptions& o, const std::string& spec_abs,
                                    const Submission& s) {
  std::vector<std::string> argv = {"fiatlux",      "grade-one", "--spec",         spec_abs,
                                   "--submission", s.dir,       "--backend",      o.backend,
                                   "--quality",    o.quality,   "--version-text", o.version};
  // One thread and one GL context per child: the jobs are the parallelism (docs/GRADING.md).
  argv.push_back("--serial");
  argv.push_back("--draw-limit");
  argv.push_back(std::to_string(o.timeout_s));
  if (!o.scene.empty()) {
    argv.push_back("--scene");
    argv.push_back(o.scene);
  }
  for (const auto& f : o.formats) {
    argv.push_back("--format");
    argv.push_back(f);
  }
  return argv;
}

constexpr const char* kTempRootPrefix = "fiatlux-grade.";

// The children's folders of a run that was killed (kill -9: no chance to clean up) are removed by
// the next run: fiatlux-grade.PID.XXXXXX whose PID is no longer a process.
void remove_abandoned_temp_roots(const std::string& base) {
  std::error_code ec;
  const std::string prefix = kTempRootPrefix;
  for (fs::directory_iterator it(base, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const size_t dot = rest.find('.');
    if (dot == std::string::npos || dot == 0 || dot > 9 ||
        rest.find_first_not_of("0123456789") != dot)
      continue;
    const auto pid = static_cast<pid_t>(std::stol(rest.substr(0, dot)));
    if (::kill(pid, 0) != 0 && errno == ESRCH) remove_tree(it->path().string());
  }
}

std::vector<std::string> child_env() {
  std::vector<std::string> over = {"MESA_SHADER_CACHE_DISABLE=true"};
  // One submission per core is the parallelism; llvmpipe's own rasterizer threads would compete
  // with the other jobs and reserve address space under the cap. LP_NUM_THREADS=0 draws inline.
  if (!std::getenv("LP_NUM_THREADS")) over.push_back("LP_NUM_THREADS=0");
  return environment_with(over);
}

}  // namespace

int available_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN)));
}

namespace {

// One `fiatlux grade` run: the options checked, the submissions selected, each result written
// atomically as its child ends, the summary kept current. A submission whose child ran past the
// wall-clock safety limit (fiatlux's own work ran long) is graded once more, alone, after the
// batch, and only that second result is reported.
class GradeRun {
 public:
  explicit GradeRun(const GradeOptions& o) : o_(o) {}
  int run();

 private:
  int prepare();  // kExitOk: go on; otherwise the exit status
  void select();
  void save(const std::string& name, Decided& d, double wall_s);
  void save_refused();
  bool run_pass(const std::vector<Job>& jobs, int parallel, std::vector<Job>* retry);
  int finish(bool finished);
  std::vector<std::string> pending() const;

  const GradeOptions& o_;
  GradeOptions opts_;  // o_ with the formats cleaned
  std::optional<spec::Spec> spec_;
  std::string spec_text_, spec_abs_, out_, temp_root_;
  OutFolderLock lock_;
  std::vector<Submission> selected_;
  std::vector<NotGraded> skipped_;
  check::CheckResult unrendered_;
  report::ReportContext context_;
  GradeSettings settings_;
  std::map<std::string, StudentRow> rows_;
  std::map<std::string, std::string> fingerprints_;
  std::vector<Job> jobs_;
  // Submissions whose files are refused (a link, a pipe, a device, a hard link out of the folder):
  // their result is the reason, decided here; no child reads anything.
  std::vector<std::pair<std::string, std::string>> refused_;
  std::map<std::string, int> grader_failures_;  // the grader's own failures, by reason
  std::unique_ptr<Progress> progress_;
};

int GradeRun::prepare() {
  const auto names = format_names();
  for (const auto& f : o_.formats) {
    if (std::find(names.begin(), names.end(), f) != names.end() || f == "json") continue;
    std::string others;
    for (const auto& n : names) others += (others.empty() ? "" : ", ") + n;
    return usage("unknown --format '" + f + "' (json is always written; others: " + others + ")");
  }
  opts_ = o_;
  opts_.formats.clear();
  for (const auto& f : o_.formats)
    if (f != "json" &&
        std::find(opts_.formats.begin(), opts_.formats.end(), f) == opts_.formats.end())
      opts_.formats.push_back(f);
  if (!(o_.timeout_s > 0) || o_.memory_mb < 0 || o_.jobs < 0 || o_.wall_limit_s < 0)
    return usage("--timeout must be > 0, --wall-limit, --memory and --jobs ≥ 0");
  if (!check::parse_quality(o_.quality)) return usage("--quality is quick, standard or thorough");
  auto spec = spec::load_spec(o_.spec);
  if (!spec) return usage(spec.error().format());
  if (!o_.scene.empty()) {  // an unknown scene is a usage error before any child runs
    if (auto sc = spec::select_scene(*spec, o_.scene); !sc) return usage(sc.error().format());
  }
  spec_ = std::move(*spec);
  spec_text_ = read_whole(o_.spec).value_or("");
  std::error_code ec;
  if (!fs::is_directory(o_.submissions, ec))
    return usage("the submissions folder '" + o_.submissions + "' is not a folder");
  if (auto st = make_dirs(o_.out); !st) return internal(st.error());
  out_ = fs::canonical(o_.out, ec).string();
  if (ec)
    return internal(make_error(ErrorKind::Internal,
                               "cannot enter the out folder '" + o_.out + "': " + ec.message()));
  spec_abs_ = fs::absolute(o_.spec).string();
  // One grader per out folder, and a folder that takes files, before anything is graded.
  if (auto st = lock_.acquire(out_, "fiatlux grade"); !st) {
    if (!lock_.busy()) return internal(st.error());
    std::cerr << "fiatlux grade: error: " << st.error().message << "\n  hint: " << st.error().hint
              << "\n";
    return kExitUsage;
  }
  if (auto st = check_writable(out_); !st) return internal(st.error());
  return kExitOk;
}

void GradeRun::select() {
  std::vector<NotGraded> all_skipped;
  selected_ = select_shard(list_submissions(o_.submissions, out_, all_skipped), o_.shard);
  skipped_ = select_shard(all_skipped, o_.shard);
  unrendered_ = unrendered_template(*spec_);
  context_ = report_context(*spec_, nullptr, nullptr, o_.version);
  std::error_code ec;
  for (const auto& s : selected_) {
    const std::string dir = out_ + "/" + s.name;
    const std::string fp =
        inputs_fingerprint(spec_text_, s, spec_->vertex_file, spec_->fragment_file);
    fingerprints_[s.name] = fp;
    if (fs::is_directory(dir, ec)) remove_stale_temporaries(dir);
    nlohmann::json report;
    if (!o_.force && complete(dir, s.name, fp, opts_, report)) {
      rows_[s.name] = row_from_report(s.name, report);
      continue;
    }
    std::string why;
    for (const auto& f : {spec_->vertex_file, spec_->fragment_file}) {
      const FileIdentity id = identify_submission_file(s.dir, f, 0);
      if (why.empty() && id.state.rfind("refused: ", 0) == 0) why = id.state.substr(9);
    }
    if (!why.empty()) refused_.emplace_back(s.name, why);
    else jobs_.push_back({s.name, child_argv(opts_, spec_abs_, s)});
  }
  remove_stale_temporaries(out_);
}

std::vector<std::string> GradeRun::pending() const {
  std::vector<std::string> p;
  for (const auto& s : selected_)
    if (!rows_.count(s.name)) p.push_back(s.name);
  return p;
}

// A result is written or nothing is: a write that fails leaves the submission pending.
void GradeRun::save(const std::string& name, Decided& d, double wall_s) {
  put_submission(d.report, name);
  d.report["inputs"] = fingerprints_[name];
  if (!d.report["timings"].is_object()) d.report["timings"] = nlohmann::json::object();
  d.report["timings"]["wall_ms"] = std::round(wall_s * 1e4) / 10;
  const std::string dir = out_ + "/" + name;
  Status st = make_dirs(dir);
  for (auto it = d.files.begin(); st && it != d.files.end(); ++it)
    st = report::write_file_atomic(dir + "/" + it->first, it->second, ErrorKind::Internal);
  if (st)
    st = report::write_file_atomic(dir + "/report.json", report_text(d.report),
                                   ErrorKind::Internal);  // last: the mark
  if (!st) {
    const std::string& m = st.error().message;
    const size_t colon = m.rfind(": ");
    grader_failures_["cannot write a result into '" + out_ + "'" +
                     (colon == std::string::npos ? "" : m.substr(colon))]++;
    return;
  }
  rows_[name] = row_from_report(name, d.report);
  const auto& r = rows_[name];
  progress_->finished(shown_name(name), r.verdict, r.score, r.max_score,
                      visible_text(r.error, false), wall_s);
}

void GradeRun::save_refused() {
  for (auto& [name, why] : refused_) {
    Decided d;
    d.result = error_result(unrendered_, why, {}, false);
    d.report = make_report(d.result, context_.points, context_.scoring);
    d.report["error_stage"] = "files";
    for (auto& [file, content] : render_formats(d.result, opts_.formats, context_))
      d.files[file] = content;
    save(name, d, 0.0);
  }
}

// The children of `jobs`, `parallel` at a time. With `retry`, a child stopped at the wall-clock
// safety limit is put there instead of being reported. False when a signal stopped the run.
bool GradeRun::run_pass(const std::vector<Job>& jobs, int parallel, std::vector<Job>* retry) {
  SchedulerConfig cfg;
  cfg.exe = o_.self_exe;
  cfg.env = child_env();
  cfg.temp_root = temp_root_;
  cfg.limits.memory_mb = settings_.memory_mb;
  cfg.limits.cpu_s = settings_.cpu_cap_s;
  cfg.timeout_s = settings_.wall_limit_s;
  cfg.jobs = parallel;
  auto on_done = [&](const Job& job, const ChildEnd& end, double wall_s) {
    Decided d = decide(end, settings_, unrendered_, opts_.formats, context_);
    if (d.ours) {  // not the student's: no result, the submission stays pending
      grader_failures_[d.error]++;
      return;
    }
    if (d.wall_limit && retry) {
      retry->push_back(job);
      return;
    }
    save(job.name, d, wall_s);
  };
  auto tick = [&] { (void)write_summary(out_, rows_, pending(), skipped_); };
  return run_jobs(cfg, jobs, on_done, tick, 5.0);
}

int GradeRun::run() {
  if (int code = prepare(); code != kExitOk) return code;
  select();
  progress_ =
      std::make_unique<Progress>(static_cast<int>(selected_.size()), static_cast<int>(rows_.size()),
                                 ::isatty(2) == 1, o_.quiet);
  for (const auto& e : skipped_)
    progress_->message("not graded: '" + shown_name(e.name) + "': " + e.reason);
  settings_.timeout_s = o_.timeout_s;
  settings_.wall_limit_s = o_.wall_limit_s > 0 ? o_.wall_limit_s : kWallLimitFactor * o_.timeout_s;
  settings_.memory_mb = o_.memory_mb;
  if (kAddressSanitizer && settings_.memory_mb > 0) {
    progress_->message(
        "built with AddressSanitizer: the memory cap is off (ASan reserves terabytes "
        "of address space)");
    settings_.memory_mb = 0;
  }
  // The CPU cap backs the wall-clock limit for a child that no clock reaches (it is fiatlux's own
  // work that runs that long: the student's draws stop at the timeout).
  settings_.cpu_cap_s = static_cast<int>(std::ceil(settings_.wall_limit_s)) + 1;
  save_refused();

  const std::string temp_base = std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp";
  remove_abandoned_temp_roots(temp_base);
  temp_root_ = temp_base + "/" + kTempRootPrefix + std::to_string(::getpid()) + ".XXXXXX";
  const bool have_temp = !jobs_.empty() && ::mkdtemp(temp_root_.data()) != nullptr;
  if (!jobs_.empty() && !have_temp) {
    // Nothing can run: every submission stays pending, the batch says why once.
    grader_failures_["cannot create a temporary folder in '" + temp_base +
                     "': " + std::strerror(errno) + " (TMPDIR)"] += static_cast<int>(jobs_.size());
  }
  install_stop_handlers();
  bool finished = true;
  if (have_temp) {
    std::vector<Job> retry;
    finished = run_pass(jobs_, o_.jobs > 0 ? o_.jobs : available_cpus(), &retry);
    if (finished && !retry.empty()) {
      progress_->message("grading " + std::to_string(retry.size()) +
                         " submission(s) again, alone: the first try ran past the safety limit");
      finished = run_pass(retry, 1, nullptr);
    }
    remove_tree(temp_root_);
  }
  return finish(finished);
}

int GradeRun::finish(bool finished) {
  const auto st = write_summary(out_, rows_, pending(), skipped_);
  progress_->done();
  if (!st) {
    std::cerr << "fiatlux grade: error: " << visible_text(st.error().message) << "\n";
    return kExitInternal;
  }
  if (!o_.quiet) std::cout << summary_text(summary_json(rows_, pending(), skipped_)) << std::flush;
  if (!finished) {
    std::cerr << "fiatlux grade: stopped by a signal; " << pending().size()
              << " submissions left: run the same command again to grade them\n";
    return signal_exit_status(stop_signal());
  }
  if (grader_failures_.empty()) return kExitOk;
  int n = 0;
  for (const auto& [why, count] : grader_failures_) n += count;
  std::cerr << "fiatlux grade: error: the grader itself failed on " << n
            << (n == 1 ? " submission" : " submissions")
            << " (not the students' doing: no result was saved, they are pending):\n";
  for (const auto& [why, count] : grader_failures_)
    std::cerr << "  " << visible_text(why, false) << " (" << count << ")\n";
  std::cerr << "  hint: fix the cause and run the same command again: it grades the pending "
               "ones\n";
  return kExitInternal;
}

}  // namespace

int run_grade(const GradeOptions& o) { return GradeRun(o).run(); }

}  // namespace fiatlux::grade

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
#include <set>

#include "grade/alloc_watch.h"
#include "grade/files.h"
#include "grade/grade.h"
#include "grade/json_get.h"
#include "grade/outcome.h"
#include "grade/progress.h"
#include "grade/result.h"
#include "grade/scheduler.h"
#include "grade/submissions.h"
#include "grade/summary.h"
#include "spec/scenes.h"
#include "spec/spec.h"

namespace fiatlux::grade {
namespace {
namespace fs = std::filesystem;

int usage(const std::string& message) {
  std::cerr << "fiatlux grade: error: " << message << "\n";
  return kGradeUsage;
}

// A result counts as complete when report.json (written last) is whole, belongs to these inputs
// (same spec text, same shader bytes) and every requested format's file is there.
bool complete(const std::string& dir, const std::string& name, const std::string& fingerprint,
              const GradeOptions& o, nlohmann::json& report) {
  auto text = read_whole(dir + "/report.json");
  if (!text) return false;
  report = nlohmann::json::parse(*text, nullptr, false);
  if (!report.is_object() || get_string(report, "submission") != name ||
      get_string(report, "inputs") != fingerprint)
    return false;
  if (o.retry_errors && get_string(report, "verdict") == "error") return false;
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

int run_grade(const GradeOptions& o) {
  for (const auto& f : o.formats) {
    const auto names = format_names();
    if (std::find(names.begin(), names.end(), f) == names.end() && f != "json")
      return usage(
          "unknown --format '" + f +
          "' (json is always written; others: text, gradescope, prairielearn, junit, html)");
  }
  std::vector<std::string> formats;
  for (const auto& f : o.formats)
    if (f != "json" && std::find(formats.begin(), formats.end(), f) == formats.end())
      formats.push_back(f);
  if (!(o.timeout_s > 0) || o.memory_mb < 0 || o.jobs < 0)
    return usage("--timeout must be > 0, --memory and --jobs ≥ 0");
  if (!check::parse_quality(o.quality)) return usage("--quality is quick, standard or thorough");
  auto spec = spec::load_spec(o.spec);
  if (!spec) return usage(spec.error().format());
  if (!o.scene.empty()) {  // an unknown scene is a usage error before any child runs
    if (auto s = spec::select_scene(*spec, o.scene); !s) return usage(s.error().format());
  }
  const std::string spec_text = read_whole(o.spec).value_or("");
  std::error_code ec;
  if (!fs::is_directory(o.submissions, ec))
    return usage("the submissions folder '" + o.submissions + "' is not a folder");
  if (auto st = make_dirs(o.out); !st) return usage(st.error().message);
  const std::string out = fs::canonical(o.out).string();
  const std::string spec_abs = fs::absolute(o.spec).string();

  std::vector<std::string> skipped;
  const auto selected = select_shard(list_submissions(o.submissions, out, skipped), o.shard);
  GradeOptions opts = o;
  opts.formats = formats;

  std::map<std::string, StudentRow> rows;
  std::vector<Job> jobs;
  std::map<std::string, std::string> fingerprints;
  for (const auto& s : selected) {
    const std::string dir = out + "/" + s.name;
    const std::string fp = inputs_fingerprint(spec_text, s, spec->vertex_file, spec->fragment_file);
    fingerprints[s.name] = fp;
    if (fs::is_directory(dir, ec)) remove_stale_temporaries(dir);
    nlohmann::json report;
    if (!o.force && complete(dir, s.name, fp, opts, report)) {
      rows[s.name] = row_from_report(s.name, report);
      continue;
    }
    jobs.push_back({s.name, child_argv(opts, spec_abs, s)});
  }
  remove_stale_temporaries(out);

  Progress progress(static_cast<int>(selected.size()), static_cast<int>(rows.size()),
                    ::isatty(2) == 1, o.quiet);
  for (const auto& name : skipped)
    progress.message("skipped '" + name + "': not a submission folder");
  auto pending = [&] {
    std::vector<std::string> p;
    for (const auto& s : selected)
      if (!rows.count(s.name)) p.push_back(s.name);
    return p;
  };

  const check::CheckResult unrendered = unrendered_template(*spec);
  const report::ReportContext context = report_context(*spec, nullptr, nullptr, o.version);
  int memory_mb = o.memory_mb;
  if (kAddressSanitizer && memory_mb > 0) {
    progress.message(
        "built with AddressSanitizer: the memory cap is off (ASan reserves terabytes "
        "of address space)");
    memory_mb = 0;
  }
  GradeSettings settings;
  settings.timeout_s = o.timeout_s;
  settings.memory_mb = memory_mb;
  settings.cpu_cap_s = static_cast<int>(std::ceil(2 * o.timeout_s)) + 1;

  const std::string temp_base = std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp";
  remove_abandoned_temp_roots(temp_base);
  std::string temp_root =
      temp_base + "/" + kTempRootPrefix + std::to_string(::getpid()) + ".XXXXXX";
  if (!::mkdtemp(temp_root.data())) return usage("cannot create a temporary folder");

  SchedulerConfig cfg;
  cfg.exe = o.self_exe;
  cfg.env = child_env();
  cfg.temp_root = temp_root;
  cfg.limits.memory_mb = memory_mb;
  cfg.limits.cpu_s = settings.cpu_cap_s;
  cfg.timeout_s = o.timeout_s;
  cfg.jobs = o.jobs > 0 ? o.jobs : available_cpus();

  int write_errors = 0;
  auto on_done = [&](const Job& job, const ChildEnd& end, double wall_s) {
    Decided d = decide(end, settings, unrendered, formats, context);
    d.report["submission"] = job.name;
    d.report["inputs"] = fingerprints[job.name];
    if (!d.report["timings"].is_object()) d.report["timings"] = nlohmann::json::object();
    d.report["timings"]["wall_ms"] = std::round(wall_s * 1e4) / 10;
    const std::string dir = out + "/" + job.name;
    Status st = make_dirs(dir);
    for (auto it = d.files.begin(); st && it != d.files.end(); ++it)
      st = write_atomic(dir + "/" + it->first, it->second);
    if (st) st = write_atomic(dir + "/report.json", d.report.dump(2) + "\n");  // last: the mark
    if (!st) {
      ++write_errors;
      progress.message("cannot write the result of '" + job.name + "': " + st.error().message);
      return;
    }
    rows[job.name] = row_from_report(job.name, d.report);
    const auto& r = rows[job.name];
    progress.finished(job.name, r.verdict, r.score, r.max_score, r.error, wall_s);
  };
  auto tick = [&] { (void)write_summary(out, rows, pending()); };

  install_stop_handlers();
  const bool finished = run_jobs(cfg, jobs, on_done, tick, 5.0);
  remove_tree(temp_root);
  const auto st = write_summary(out, rows, pending());
  progress.done();
  if (!st) {
    std::cerr << "fiatlux grade: error: " << st.error().message << "\n";
    return kGradeInternal;
  }
  if (!o.quiet) std::cout << summary_text(summary_json(rows, pending())) << std::flush;
  if (!finished) {
    std::cerr << "fiatlux grade: stopped by a signal; " << pending().size()
              << " submissions left: run the same command again to grade them\n";
    return 128 + stop_signal();
  }
  return write_errors ? kGradeInternal : kGradeDone;
}

}  // namespace fiatlux::grade

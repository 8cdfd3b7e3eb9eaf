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
#include <set>

#include "grade/alloc_watch.h"
#include "grade/files.h"
#include "grade/grade.h"
#include "grade/json_get.h"
#include "grade/lock.h"
#include "grade/names.h"
#include "grade/outcome.h"
#include "grade/progress.h"
#include "grade/result.h"
#include "grade/scheduler.h"
#include "grade/submissions.h"
#include "grade/submission_files.h"
#include "grade/summary.h"
#include "common/strings.h"
#include "spec/scenes.h"
#include "spec/spec.h"

namespace fiatlux::grade {
namespace {
namespace fs = std::filesystem;

int usage(const std::string& message) {
  std::cerr << "fiatlux grade: error: " << visible_text(message) << "\n";
  return kGradeUsage;
}

int internal(const Error& e) {
  std::cerr << "fiatlux grade: error: " << visible_text(e.message) << "\n";
  if (!e.hint.empty()) std::cerr << "  hint: " << visible_text(e.hint) << "\n";
  return kGradeInternal;
}

// report.json's text: names.h's form for the name, and never an exception for a stray byte.
std::string report_text(const nlohmann::json& report) {
  return report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void put_submission(nlohmann::json& report, const std::string& name) {
  bool escaped = false;
  report["submission"] = json_name(name, &escaped);
  if (escaped)
    report["submission_escaped"] = true;
  else
    report.erase("submission_escaped");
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
  if (auto st = make_dirs(o.out); !st) return internal(st.error());
  const std::string out = fs::canonical(o.out, ec).string();
  if (ec) return internal(make_error(ErrorKind::Internal, "cannot enter the out folder '" + o.out +
                                                              "': " + ec.message()));
  const std::string spec_abs = fs::absolute(o.spec).string();
  // One grader per out folder, and a folder that takes files, before anything is graded.
  OutFolderLock lock;
  if (auto st = lock.acquire(out, "fiatlux grade"); !st) {
    if (lock.busy()) {
      std::cerr << "fiatlux grade: error: " << st.error().message << "\n  hint: "
                << st.error().hint << "\n";
      return kGradeUsage;
    }
    return internal(st.error());
  }
  if (auto st = check_writable(out); !st) return internal(st.error());

  std::vector<NotGraded> all_skipped;
  const auto selected =
      select_shard(list_submissions(o.submissions, out, all_skipped), o.shard);
  const auto skipped = select_shard(all_skipped, o.shard);
  GradeOptions opts = o;
  opts.formats = formats;

  const check::CheckResult unrendered = unrendered_template(*spec);
  const report::ReportContext context = report_context(*spec, nullptr, nullptr, o.version);
  std::map<std::string, StudentRow> rows;
  std::vector<Job> jobs;
  std::map<std::string, std::string> fingerprints;
  // Submissions whose files are refused (a link, a pipe, a device, a hard link out of the folder):
  // their result is the reason, decided here; no child reads anything.
  std::vector<std::pair<std::string, std::string>> refused;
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
    std::string why;
    for (const auto& f : {spec->vertex_file, spec->fragment_file}) {
      const FileIdentity id = identify_submission_file(s.dir, f, 0);
      if (why.empty() && id.state.rfind("refused: ", 0) == 0) why = id.state.substr(9);
    }
    if (!why.empty()) {
      refused.emplace_back(s.name, why);
      continue;
    }
    jobs.push_back({s.name, child_argv(opts, spec_abs, s)});
  }
  remove_stale_temporaries(out);

  Progress progress(static_cast<int>(selected.size()), static_cast<int>(rows.size()),
                    ::isatty(2) == 1, o.quiet);
  for (const auto& e : skipped)
    progress.message("not graded: '" + shown_name(e.name) + "': " + e.reason);
  auto pending = [&] {
    std::vector<std::string> p;
    for (const auto& s : selected)
      if (!rows.count(s.name)) p.push_back(s.name);
    return p;
  };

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

  // A result is written or nothing is: a write that fails leaves the submission pending.
  int write_errors = 0;
  std::map<std::string, int> grader_failures;  // the grader's own failures, by reason
  auto save = [&](const std::string& name, Decided& d, double wall_s) {
    put_submission(d.report, name);
    d.report["inputs"] = fingerprints[name];
    if (!d.report["timings"].is_object()) d.report["timings"] = nlohmann::json::object();
    d.report["timings"]["wall_ms"] = std::round(wall_s * 1e4) / 10;
    const std::string dir = out + "/" + name;
    Status st = make_dirs(dir);
    for (auto it = d.files.begin(); st && it != d.files.end(); ++it)
      st = write_atomic(dir + "/" + it->first, it->second);
    if (st) st = write_atomic(dir + "/report.json", report_text(d.report));  // last: the mark
    if (!st) {
      ++write_errors;
      const std::string& m = st.error().message;
      const size_t colon = m.rfind(": ");
      grader_failures["cannot write a result into '" + out + "'" +
                      (colon == std::string::npos ? "" : m.substr(colon))]++;
      return;
    }
    rows[name] = row_from_report(name, d.report);
    const auto& r = rows[name];
    progress.finished(shown_name(name), r.verdict, r.score, r.max_score,
                      visible_text(r.error, false), wall_s);
  };
  for (auto& [name, why] : refused) {
    Decided d;
    d.result = error_result(unrendered, why, {}, false);
    d.report = make_report(d.result, context.points, context.scoring);
    d.report["error_stage"] = "files";
    for (auto& [file, content] : render_formats(d.result, formats, context)) d.files[file] = content;
    save(name, d, 0.0);
  }

  const std::string temp_base = std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp";
  remove_abandoned_temp_roots(temp_base);
  std::string temp_root =
      temp_base + "/" + kTempRootPrefix + std::to_string(::getpid()) + ".XXXXXX";
  const bool have_temp = !jobs.empty() && ::mkdtemp(temp_root.data()) != nullptr;
  if (!jobs.empty() && !have_temp) {
    // Nothing can run: every submission stays pending, the batch says why once.
    grader_failures["cannot create a temporary folder in '" + temp_base +
                    "': " + std::strerror(errno) + " (TMPDIR)"] +=
        static_cast<int>(jobs.size());
  }

  SchedulerConfig cfg;
  cfg.exe = o.self_exe;
  cfg.env = child_env();
  cfg.temp_root = temp_root;
  cfg.limits.memory_mb = memory_mb;
  cfg.limits.cpu_s = settings.cpu_cap_s;
  cfg.timeout_s = o.timeout_s;
  cfg.jobs = o.jobs > 0 ? o.jobs : available_cpus();

  auto on_done = [&](const Job& job, const ChildEnd& end, double wall_s) {
    Decided d = decide(end, settings, unrendered, formats, context);
    if (d.ours) {  // not the student's: no result, the submission stays pending
      grader_failures[d.error]++;
      return;
    }
    save(job.name, d, wall_s);
  };
  auto tick = [&] { (void)write_summary(out, rows, pending(), skipped); };

  install_stop_handlers();
  const bool finished = have_temp ? run_jobs(cfg, jobs, on_done, tick, 5.0) : true;
  if (have_temp) remove_tree(temp_root);
  const auto st = write_summary(out, rows, pending(), skipped);
  progress.done();
  if (!st) {
    std::cerr << "fiatlux grade: error: " << visible_text(st.error().message) << "\n";
    return kGradeInternal;
  }
  if (!o.quiet) std::cout << summary_text(summary_json(rows, pending(), skipped)) << std::flush;
  if (!finished) {
    std::cerr << "fiatlux grade: stopped by a signal; " << pending().size()
              << " submissions left: run the same command again to grade them\n";
    return 128 + stop_signal();
  }
  if (!grader_failures.empty()) {
    int n = 0;
    for (const auto& [why, count] : grader_failures) n += count;
    std::cerr << "fiatlux grade: error: the grader itself failed on " << n
              << (n == 1 ? " submission" : " submissions")
              << " (not the students' doing: no result was saved, they are pending):\n";
    for (const auto& [why, count] : grader_failures)
      std::cerr << "  " << visible_text(why, false) << " (" << count << ")\n";
    std::cerr << "  hint: fix the cause and run the same command again: it grades the pending "
                 "ones\n";
    return kGradeInternal;
  }
  (void)write_errors;
  return kGradeDone;
}

}  // namespace fiatlux::grade

#include "grade/internal/outcome.h"

#include "grade/internal/json_get.h"
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>

#include "grade/result.h"
#include "grade/internal/protocol.h"
#include "grade/sandbox.h"

namespace fiatlux::grade {
namespace {

bool contains(const std::string& s, const char* needle) {
  return s.find(needle) != std::string::npos;
}

// Signs in stderr that the child ran out of address space: glslang's or our std::bad_alloc, LLVM's
// report_bad_alloc_error, glibc's and Mesa's messages.
bool memory_words(const std::string& err) {
  return contains(err, "bad_alloc") || contains(err, "out of memory") ||
         contains(err, "Out of memory") || contains(err, "Cannot allocate memory") ||
         contains(err, "failed to allocate") || contains(err, "mmap failed");
}

std::string last_line(const std::string& s) {
  size_t end = s.find_last_not_of("\n\r ");
  if (end == std::string::npos) return "";
  size_t start = s.rfind('\n', end);
  start = start == std::string::npos ? 0 : start + 1;
  start = std::min(s.find_first_not_of(" \t", start), end);
  std::string line = s.substr(start, end - start + 1);
  if (line.size() > 200) line = line.substr(0, 200) + "...";
  return line;
}

}  // namespace

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

ChildRecords parse_records(const std::string& out) {
  ChildRecords rec;
  size_t pos = 0;
  while (pos < out.size()) {
    size_t nl = out.find('\n', pos);
    if (nl == std::string::npos) break;  // a torn last line: the child died writing it
    auto j = nlohmann::json::parse(out.begin() + static_cast<std::ptrdiff_t>(pos),
                                   out.begin() + static_cast<std::ptrdiff_t>(nl), nullptr, false);
    pos = nl + 1;
    using namespace protocol;
    if (!j.is_object() || !j.contains(kRecord) || !j[kRecord].is_string()) continue;
    const std::string kind = j[kRecord];
    if (kind == kLint && j.contains("lint")) rec.lint = j["lint"];
    if (kind == kReport && j.contains("report") && j["report"].is_object())
      rec.report = j["report"];
    if (kind == kFile && get_string(j, "name") != "" && j.contains("content") &&
        j["content"].is_string())
      rec.files[j["name"].get<std::string>()] = j["content"].get<std::string>();
    if (kind == kDone) rec.done = true;
    if (kind == kOom) rec.oom = true;
    if (kind == kDrawLimit) rec.draw_limit_s = std::max(get_number(j, "limit_s"), 1e-9);
  }
  return rec;
}

Failure failure_reason(const ChildEnd& end, const ChildRecords& rec, const GradeSettings& s) {
  if (end.interrupted) return {"interrupted", true};
  if (!end.spawn_error.empty()) return {"cannot start the grader: " + end.spawn_error, true};
  if (rec.done && rec.report && !end.output_overflow) return {};
  if (end.timed_out)
    return {"fiatlux's own work on this submission ran past its " + seconds_text(s.wall_limit_s) +
                " safety limit (not the student's doing: the shader's draws stayed within the " +
                seconds_text(s.timeout_s) + " limit)",
            false};
  if (end.output_overflow) return {"wrote too much output", false};
  const int st = end.wait_status;
  const bool signaled = WIFSIGNALED(st);
  const int sig = signaled ? WTERMSIG(st) : 0;
  const std::string memory = "over the " + std::to_string(s.memory_mb) + " MB memory cap";
  if (rec.oom || (WIFEXITED(st) && WEXITSTATUS(st) == kExitOutOfMemory)) return {memory, false};
  if (sig == SIGXCPU || (sig == SIGKILL && s.cpu_cap_s > 0 && end.cpu_s >= s.cpu_cap_s))
    return {"over the " + std::to_string(s.cpu_cap_s) + " s CPU-time cap", false};
  const bool near_cap =
      s.memory_mb > 0 && end.peak_as_kb >= static_cast<long>(s.memory_mb) * 1024L * 9 / 10;
  if (memory_words(end.stderr_tail) || (signaled && near_cap)) return {memory, false};
  const char* who = rec.lint ? "the GL driver" : "the compiler";
  if (signaled) return {std::string(who) + " crashed (" + signal_name(sig) + ")", false};
  const std::string line = last_line(end.stderr_tail);
  return {"the grader stopped with exit status " + std::to_string(WEXITSTATUS(st)) +
              (line.empty() ? "" : ": " + line),
          true};
}

Decided decide(const ChildEnd& end, const GradeSettings& settings,
               const check::CheckResult& unrendered, const std::vector<std::string>& formats,
               const report::ReportContext& context) {
  const ChildRecords rec = parse_records(end.out);
  Decided d;
  if (rec.draw_limit_s > 0 && !end.interrupted) {  // the student's: their shader did not finish
    const DiagnosticSink lint = rec.lint ? diagnostics_from_json(*rec.lint) : DiagnosticSink{};
    d.result = draw_limit_result(unrendered, rec.draw_limit_s, lint);
    d.report = make_report(d.result, context.points, context.scoring);
    d.report["draw_limit_s"] = rec.draw_limit_s;
    d.report["fail_reason"] = draw_limit_message(rec.draw_limit_s);
    for (auto& [name, content] : render_formats(d.result, formats, context))
      d.files[name] = content;
    return d;
  }
  const Failure failure = failure_reason(end, rec, settings);
  d.error = failure.reason;
  d.ours = failure.ours;
  d.wall_limit = end.timed_out && !end.interrupted;
  if (d.error.empty()) {
    d.from_child = true;
    d.report = *rec.report;
    d.files = rec.files;
    if (get_string(d.report, "verdict") == check::verdict_name(check::Verdict::Error))
      d.error = get_string(d.report, "error", "error");
    // The check's own "error" verdict (no GL driver, a draw the driver refused): the grader's.
    d.ours = d.report.value("grader_failure", false);
    return d;
  }
  const DiagnosticSink lint = rec.lint ? diagnostics_from_json(*rec.lint) : DiagnosticSink{};
  d.result = error_result(unrendered, d.error, lint, failure.ours);
  d.report = make_report(d.result, context.points, context.scoring);
  d.report["error_stage"] = rec.lint ? "render" : "lint";
  for (auto& [name, content] : render_formats(d.result, formats, context)) d.files[name] = content;
  return d;
}

}  // namespace fiatlux::grade

// How a child's end becomes the submission's result, without running one: fabricated ends.
#include "grade/internal/outcome.h"

#include <gtest/gtest.h>
#include <signal.h>

#include "check/check.h"
#include "common/rule_ids.h"
#include "grade/result.h"
#include "report/lint_report.h"
#include "spec/spec.h"

namespace fiatlux::grade {
namespace {

int signaled(int sig) { return sig; }                // wait status of a death by signal
int exited(int code) { return (code & 0xff) << 8; }  // wait status of an exit

const std::string kLint =
    R"({"record":"lint","lint":{"diagnostics":[{"severity":"warning","rule":"uniform-unused",)"
    R"("file":"shader.frag","line":3,"column":7,"message":"m","hint":"h"}],"errors":0,"warnings":1}})"
    "\n";

GradeSettings settings() {
  GradeSettings s;
  s.timeout_s = 10;
  s.wall_limit_s = 60;
  s.memory_mb = 2048;
  s.cpu_cap_s = 21;
  return s;
}

TEST(Records, ParsedLineByLineATornLastLineIgnored) {
  auto rec = parse_records(kLint + R"({"record":"file","name":"report.txt","content":"x\ny"})"
                                   "\n"
                                   "not json\n"
                                   R"({"record":"report","report":{"verdict":"pass"}})"
                                   "\n"
                                   R"({"record":"done"})"
                                   "\n"
                                   R"({"record":"repo)");
  ASSERT_TRUE(rec.lint);
  EXPECT_EQ((*rec.lint)["warnings"], 1);
  EXPECT_EQ(rec.files.at("report.txt"), "x\ny");
  ASSERT_TRUE(rec.report);
  EXPECT_TRUE(rec.done);
  EXPECT_FALSE(rec.oom);
}

TEST(Failure, EachWayAChildCanEnd) {
  const auto s = settings();
  ChildEnd e;
  e.wait_status = exited(0);
  e.out = R"({"record":"report","report":{}})"
          "\n"
          R"({"record":"done"})"
          "\n";
  EXPECT_EQ(failure_reason(e, parse_records(e.out), s).reason, "");
  e.out = R"({"record":"report","report":{}})"
          "\n";  // no done: it died before the end
  e.wait_status = signaled(SIGSEGV);
  EXPECT_EQ(failure_reason(e, parse_records(e.out), s).reason, "the compiler crashed (SIGSEGV)");
  e.out = kLint;
  EXPECT_EQ(failure_reason(e, parse_records(e.out), s).reason, "the GL driver crashed (SIGSEGV)");
  e.timed_out = true;
  e.wait_status = signaled(SIGKILL);
  EXPECT_EQ(failure_reason(e, parse_records(e.out), s).reason,
            "fiatlux's own work on this submission ran past its 60 s safety limit (not the "
            "student's doing: the shader's draws stayed within the 10 s limit)");
  e.timed_out = false;
  e.out = kLint + R"({"record":"oom"})"
                  "\n";
  e.wait_status = exited(4);
  EXPECT_EQ(failure_reason(e, parse_records(e.out), s).reason, "over the 2048 MB memory cap");
  e.out = kLint;
  e.wait_status = signaled(SIGABRT);
  e.stderr_tail = "LLVM ERROR: out of memory\n";
  EXPECT_EQ(failure_reason(e, parse_records(e.out), s).reason, "over the 2048 MB memory cap");
  e.stderr_tail.clear();
  e.peak_as_kb = 2000L * 1024;  // a crash right at the cap
  EXPECT_EQ(failure_reason(e, parse_records(e.out), s).reason, "over the 2048 MB memory cap");
  e.peak_as_kb = 300L * 1024;
  EXPECT_EQ(failure_reason(e, parse_records(e.out), s).reason, "the GL driver crashed (SIGABRT)");
  e.wait_status = signaled(SIGXCPU);
  EXPECT_EQ(failure_reason(e, parse_records(e.out), s).reason, "over the 21 s CPU-time cap");
  e.wait_status = exited(3);
  e.stderr_tail = "fiatlux: internal error: boom\n  this is a bug\n";
  EXPECT_EQ(failure_reason(e, parse_records(e.out), s).reason,
            "the grader stopped with exit status 3: this is a bug");
  e.spawn_error = "cannot fork: Resource temporarily unavailable";
  EXPECT_EQ(failure_reason(e, parse_records(e.out), s).reason,
            "cannot start the grader: cannot fork: Resource temporarily unavailable");
  EXPECT_TRUE(failure_reason(e, parse_records(e.out), s).ours);
  e.spawn_error.clear();
  e.timed_out = true;
  EXPECT_FALSE(failure_reason(e, parse_records(e.out), s).ours);
}

// The unrendered template of a spec with two terms (diffuse 2 points, ambient 1).
check::CheckResult two_failed_terms() {
  check::CheckResult tmpl;
  tmpl.terms.resize(2);
  tmpl.terms[0].id = "diffuse";
  tmpl.terms[0].status = check::TermStatus::Fail;
  tmpl.terms[1].id = "ambient";
  tmpl.terms[1].status = check::TermStatus::Fail;
  return tmpl;
}

TEST(Decide, AnErrorKeepsWhatLintFoundAndScoresZeroOfTheFullTotal) {
  const check::CheckResult tmpl = two_failed_terms();
  ChildEnd e;
  e.out = kLint;
  e.timed_out = true;
  e.wait_status = signaled(SIGKILL);
  auto d = decide(e, settings(), tmpl, {"text"}, {});
  EXPECT_FALSE(d.from_child);
  EXPECT_TRUE(d.wall_limit);  // the runner grades it once more, alone
  EXPECT_EQ(d.error,
            "fiatlux's own work on this submission ran past its 60 s safety limit (not the "
            "student's doing: the shader's draws stayed within the 10 s limit)");
  EXPECT_EQ(d.report["verdict"], "error");
  EXPECT_EQ(d.report["error"],
            "fiatlux's own work on this submission ran past its 60 s safety limit (not the "
            "student's doing: the shader's draws stayed within the 10 s limit)");
  // The writers see a failed submission, not a broken grader ("tell the course staff").
  EXPECT_EQ(d.result.verdict, check::Verdict::Fail);
  EXPECT_EQ(d.report["error_stage"], "render");
  EXPECT_EQ(d.report["score"], 0.0);
  EXPECT_EQ(d.report["max_score"], 3.0);  // diffuse 2 + ambient 1
  EXPECT_EQ(d.report["lint"]["warnings"], 1);
  EXPECT_EQ(d.report["lint"]["diagnostics"][0]["rule"], "uniform-unused");
  ASSERT_TRUE(d.files.count("report.txt"));
  EXPECT_NE(d.files["report.txt"].find("shader.frag:3:7: warning: m [uniform-unused]"),
            std::string::npos);
  EXPECT_NE(d.files["report.txt"].find("error: fiatlux's own work on this submission ran past"),
            std::string::npos);
}

// The child's watchdog ended it at the draw limit: the student's fail, not an error, scored 0
// with every term failed, the lint kept, and the reason in every format.
TEST(Decide, AShaderThatNeverFinishesDrawingFailsWithTheReason) {
  const check::CheckResult tmpl = two_failed_terms();
  ChildEnd e;
  e.out = kLint + R"({"record":"draw_limit","limit_s":10,"spent_s":10.02})"
                  "\n";
  e.wait_status = exited(5);
  EXPECT_EQ(parse_records(e.out).draw_limit_s, 10.0);
  auto d = decide(e, settings(), tmpl, {"text"}, {});
  EXPECT_FALSE(d.ours);
  EXPECT_FALSE(d.wall_limit);
  EXPECT_EQ(d.error, "");
  EXPECT_EQ(d.result.verdict, check::Verdict::Fail);
  EXPECT_EQ(d.report["verdict"], "fail");
  EXPECT_FALSE(d.report.contains("error"));
  EXPECT_EQ(d.report["draw_limit_s"], 10.0);
  const std::string why = d.report["fail_reason"];
  EXPECT_NE(why.find("did not finish drawing within the 10 s limit"), std::string::npos) << why;
  EXPECT_EQ(d.report["score"], 0.0);
  EXPECT_EQ(d.report["max_score"], 3.0);
  EXPECT_EQ(d.report["lint"]["warnings"], 1);
  for (const auto& t : d.result.terms) EXPECT_EQ(t.notes, std::vector<std::string>{why}) << t.id;
  ASSERT_TRUE(d.files.count("report.txt"));
  EXPECT_NE(d.files["report.txt"].find("did not finish drawing"), std::string::npos);
  // Stopped by the run's own signal, the record is not the student's result.
  e.interrupted = true;
  EXPECT_TRUE(decide(e, settings(), tmpl, {"text"}, {}).ours);
}

TEST(Decide, TheGradersOwnFailureIsNotAResult) {
  ChildEnd e;
  e.spawn_error = "cannot fork: Resource temporarily unavailable";
  auto d = decide(e, settings(), {}, {}, {});
  EXPECT_TRUE(d.ours);  // the runner saves nothing: the submission stays pending
  ChildEnd driverless;  // the check ran and found no GL driver: its own "error" verdict
  driverless.out = R"({"record":"report","report":{"verdict":"error","error":"no EGL display",)"
                   R"("grader_failure":true}})"
                   "\n"
                   R"({"record":"done"})"
                   "\n";
  d = decide(driverless, settings(), {}, {}, {});
  EXPECT_TRUE(d.from_child);
  EXPECT_TRUE(d.ours);
  EXPECT_EQ(d.error, "no EGL display");
  ChildEnd timed;
  timed.out = kLint;
  timed.timed_out = true;
  timed.wait_status = signaled(SIGKILL);
  EXPECT_FALSE(decide(timed, settings(), {}, {}, {}).ours);  // the student's: a result
}

TEST(Result, TheCheckOwnErrorIsMarkedAsTheGradersAndTheCostMovesIntoTimings) {
  check::CheckResult r;
  r.verdict = check::Verdict::Error;
  r.error = "no GL driver";
  EXPECT_EQ(make_report(r, {}).value("grader_failure", false), true);
  r.verdict = check::Verdict::Fail;  // a submission's failure (error_result with ours false)
  EXPECT_FALSE(make_report(r, {}).contains("grader_failure"));
  check::CheckResult timed;
  timed.verdict = check::Verdict::Pass;
  timed.cost.timed = true;
  timed.cost.wall_ms_per_mpixel = 12.5;
  timed.cost.query_ms_per_mpixel = 3.0;
  timed.cost.vertex_spirv = 10;
  timed.cost.fragment_spirv = 20;
  const auto j = make_report(timed, {});
  EXPECT_EQ(j["timings"]["fragment_wall_ms_per_mpixel"], 12.5);
  EXPECT_EQ(j["timings"]["fragment_query_ms_per_mpixel"], 3.0);
  EXPECT_FALSE(j["cost"]["fragment"].contains("wall_ms_per_mpixel"));
  const auto shown = without_measured_cost(timed);
  EXPECT_FALSE(shown.cost.timed);
  EXPECT_EQ(shown.cost.fragment_spirv, 20);
}

TEST(Decide, ACompleteChildReportIsKeptAsItIs) {
  ChildEnd e;
  e.out = R"({"record":"file","name":"report.txt","content":"T"})"
          "\n"
          R"({"record":"report","report":{"verdict":"fail","score":3}})"
          "\n"
          R"({"record":"done"})"
          "\n";
  auto d = decide(e, settings(), {}, {"text"}, {});
  EXPECT_TRUE(d.from_child);
  EXPECT_EQ(d.error, "");
  EXPECT_EQ(d.report["score"], 3);
  EXPECT_EQ(d.files["report.txt"], "T");
}

TEST(Result, DiagnosticsSurviveTheirJson) {
  DiagnosticSink sink;
  sink.report(rules::kUniformMissing, Location{"shader.frag", 4, 2}, "no 'eye'", "declare it");
  sink.report(rules::kUniformUnused, Location{"shader.vert", 1, 1}, "unused");
  const auto j = report::lint_json(sink);
  EXPECT_EQ(report::lint_json(diagnostics_from_json(j)), j);
  EXPECT_TRUE(diagnostics_from_json(nlohmann::json::array()).items().empty());
}

TEST(Result, TheFullTotalIsWhatALintFailureScoresOutOf) {
  auto spec = spec::load_spec(FIATLUX_SOURCE_DIR "/specs/cse167.json");
  ASSERT_TRUE(spec) << spec.error().format();
  const auto tmpl = unrendered_template(*spec);
  ASSERT_FALSE(tmpl.terms.empty());
  // A student pair that stops at lint: run_check never reaches GL.
  auto vs = load_text_file(FIATLUX_SOURCE_DIR "/shaders/examples/seed-slides/shader.vert", "v");
  auto fs = load_text_file(FIATLUX_SOURCE_DIR "/shaders/examples/seed-slides/shader.frag", "f");
  ASSERT_TRUE(vs && fs);
  const auto student = check::run_check(*spec, *vs, *fs, {});
  ASSERT_EQ(student.verdict, check::Verdict::Fail);
  const auto a = make_report(error_result(tmpl, "timed out after 1 s", {}), spec->points);
  const auto b = make_report(student, spec->points);
  EXPECT_EQ(a["max_score"], b["max_score"]);
  EXPECT_EQ(a["score"], 0.0);
  EXPECT_EQ(a["score_items"].size(), b["score_items"].size());
}

}  // namespace
}  // namespace fiatlux::grade

// `fiatlux merge OUT... --out DIR`: the shards' per-student folders copied into one output, and
// one summary over all of them (the same summary a single run over the class writes).
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "grade/internal/files.h"
#include "report/atomic_write.h"
#include "grade/grade.h"
#include "grade/internal/names.h"
#include "grade/internal/submissions.h"
#include "grade/internal/summary.h"

namespace fiatlux::grade {
namespace {
namespace fs = std::filesystem;

// Copies one student's folder: every file atomically, report.json last (the completion mark).
Status copy_result(const fs::path& from, const fs::path& to) {
  if (auto st = make_dirs(to.string()); !st) return st;
  std::error_code ec;
  std::vector<fs::path> files;
  for (fs::directory_iterator it(from, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file() && it->path().filename().string()[0] != '.' &&
        it->path().filename() != "report.json")
      files.push_back(it->path());
  files.push_back(from / "report.json");
  for (const auto& f : files) {
    auto text = read_whole(f.string());
    if (!text) return make_error(ErrorKind::Internal, "cannot read '" + f.string() + "'");
    if (auto st =
            report::write_file_atomic((to / f.filename()).string(), *text, ErrorKind::Internal);
        !st)
      return st;
  }
  return ok_status();
}

}  // namespace

int run_merge(const MergeOptions& o) {
  if (auto st = make_dirs(o.out); !st) {
    std::cerr << "fiatlux merge: error: " << st.error().message << "\n";
    return kExitUsage;
  }
  const fs::path out = fs::canonical(o.out);
  std::map<std::string, StudentRow> rows;
  std::map<std::string, std::string> origin;
  std::set<std::string> pending;
  std::map<std::string, std::string> not_graded;  // name → reason
  int failures = 0;
  for (const auto& input : o.inputs) {
    std::error_code ec;
    if (!fs::is_directory(input, ec)) {
      std::cerr << "fiatlux merge: error: '" << input << "' is not a grade output folder\n";
      return kExitUsage;
    }
    const fs::path in = fs::canonical(input);
    if (auto s = read_whole((in / "summary.json").string())) {
      auto j = nlohmann::json::parse(*s, nullptr, false);
      std::set<std::string> escaped;
      if (j.is_object() && j.contains("pending_escaped") && j["pending_escaped"].is_array())
        for (const auto& p : j["pending_escaped"])
          if (p.is_string()) escaped.insert(p.get<std::string>());
      if (j.is_object() && j.contains("pending") && j["pending"].is_array())
        for (const auto& p : j["pending"])
          if (p.is_string())
            pending.insert(escaped.count(p) ? unescape_name(p) : p.get<std::string>());
      if (j.is_object() && j.contains("not_graded") && j["not_graded"].is_array())
        for (const auto& e : j["not_graded"]) {
          if (!e.is_object() || !e.contains("name") || !e["name"].is_string()) continue;
          const std::string n = e["name"];
          not_graded[e.value("name_escaped", false) ? unescape_name(n) : n] =
              e.value("reason", std::string());
        }
    }
    std::vector<fs::path> dirs;
    for (fs::directory_iterator it(in, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_directory()) dirs.push_back(it->path());
    std::sort(dirs.begin(), dirs.end());
    for (const auto& dir : dirs) {
      const std::string name = dir.filename().string();
      if (!safe_name(name)) continue;  // not a student's folder (OUT's own hidden files)
      auto text = read_whole((dir / "report.json").string());
      if (!text) continue;  // not graded (yet)
      auto report = nlohmann::json::parse(*text, nullptr, false);
      if (!report.is_object()) continue;
      if (origin.count(name))
        std::cerr << "fiatlux merge: warning: '" << shown_name(name) << "' is in " << origin[name]
                  << " and " << in.string() << "; keeping the latter\n";
      origin[name] = in.string();
      rows[name] = row_from_report(name, report);
      if (in != out) {
        if (auto st = copy_result(dir, out / name); !st) {
          std::cerr << "fiatlux merge: error: " << st.error().message << "\n";
          ++failures;
        }
      }
    }
  }
  std::vector<std::string> still;
  for (const auto& p : pending)
    if (!rows.count(p)) still.push_back(p);
  std::vector<NotGraded> skipped;
  for (const auto& [name, reason] : not_graded) skipped.push_back({name, reason});
  if (auto st = write_summary(out.string(), rows, still, skipped); !st) {
    std::cerr << "fiatlux merge: error: " << st.error().message << "\n";
    return kExitInternal;
  }
  std::cout << summary_text(summary_json(rows, still, skipped)) << std::flush;
  return failures ? kExitInternal : kExitOk;
}

}  // namespace fiatlux::grade

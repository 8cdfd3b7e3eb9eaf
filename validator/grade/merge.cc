// `fiatlux merge OUT... --out DIR`: the shards' per-student folders copied into one output, and
// one summary over all of them (the same summary a single run over the class writes).
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "grade/files.h"
#include "grade/grade.h"
#include "grade/submissions.h"
#include "grade/summary.h"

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
    if (auto st = write_atomic((to / f.filename()).string(), *text); !st) return st;
  }
  return ok_status();
}

}  // namespace

int run_merge(const MergeOptions& o) {
  if (auto st = make_dirs(o.out); !st) {
    std::cerr << "fiatlux merge: error: " << st.error().message << "\n";
    return kGradeUsage;
  }
  const fs::path out = fs::canonical(o.out);
  std::map<std::string, StudentRow> rows;
  std::map<std::string, std::string> origin;
  std::set<std::string> pending;
  int failures = 0;
  for (const auto& input : o.inputs) {
    std::error_code ec;
    if (!fs::is_directory(input, ec)) {
      std::cerr << "fiatlux merge: error: '" << input << "' is not a grade output folder\n";
      return kGradeUsage;
    }
    const fs::path in = fs::canonical(input);
    if (auto s = read_whole((in / "summary.json").string())) {
      auto j = nlohmann::json::parse(*s, nullptr, false);
      if (j.is_object() && j.contains("pending") && j["pending"].is_array())
        for (const auto& p : j["pending"])
          if (p.is_string()) pending.insert(p.get<std::string>());
    }
    std::vector<fs::path> dirs;
    for (fs::directory_iterator it(in, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_directory()) dirs.push_back(it->path());
    std::sort(dirs.begin(), dirs.end());
    for (const auto& dir : dirs) {
      const std::string name = dir.filename().string();
      if (!safe_name(name) || name[0] == '.') continue;
      auto text = read_whole((dir / "report.json").string());
      if (!text) continue;  // not graded (yet)
      auto report = nlohmann::json::parse(*text, nullptr, false);
      if (!report.is_object()) continue;
      if (origin.count(name))
        std::cerr << "fiatlux merge: warning: '" << name << "' is in " << origin[name] << " and "
                  << in.string() << "; keeping the latter\n";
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
  if (auto st = write_summary(out.string(), rows, still); !st) {
    std::cerr << "fiatlux merge: error: " << st.error().message << "\n";
    return kGradeInternal;
  }
  std::cout << summary_text(summary_json(rows, still)) << std::flush;
  return failures ? kGradeInternal : kGradeDone;
}

}  // namespace fiatlux::grade

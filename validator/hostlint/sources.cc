// Collecting the host sources: files as named, folders walked in a stable order.
#include <algorithm>
#include <filesystem>
#include <set>
#include <system_error>

#include "common/strings.h"
#include "hostlint/hostlint.h"

namespace fiatlux::hostlint {
namespace {

namespace fs = std::filesystem;

bool is_host_source(const fs::path& p) {
  static const std::set<std::string> exts = {".cpp", ".cc",  ".cxx", ".h",  ".hpp", ".rs",  ".js",
                                             ".mjs", ".cjs", ".jsx", ".ts", ".tsx", ".mts", ".py"};
  return exts.count(to_lower(p.extension().string())) > 0;
}

Error folder_error(const std::string& folder, const std::error_code& ec) {
  return make_error(ErrorKind::Input, "cannot read host folder '" + folder + "': " + ec.message(),
                    {}, "check the path and its permissions");
}

// The C++ sources under `folder`, sorted.
Expected<std::vector<std::string>> walk(const std::string& folder) {
  std::vector<std::string> found;
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, ec);
  if (ec) return folder_error(folder, ec);
  for (const fs::recursive_directory_iterator end; it != end; it.increment(ec)) {
    if (ec) return folder_error(folder, ec);
    const fs::path& p = it->path();
    const std::string name = p.filename().string();
    std::error_code type_ec;
    if (it->is_directory(type_ec)) {
      // Tool and build folders hold no student code (.git, .vs, CMakeFiles, node_modules, target).
      if (name.empty() || name[0] == '.' || name == "CMakeFiles" || name == "node_modules" ||
          name == "target" || name == "__pycache__")
        it.disable_recursion_pending();
      continue;
    }
    if (is_host_source(p)) found.push_back(p.string());
  }
  if (ec) return folder_error(folder, ec);
  std::sort(found.begin(), found.end());
  if (found.empty()) {
    return make_error(ErrorKind::Input,
                      "host folder '" + folder +
                          "' holds no host sources (C++ .cpp .cc .cxx .h "
                          ".hpp, Rust .rs, JavaScript/TypeScript .js .mjs .cjs .jsx .ts .tsx .mts, "
                          "Python .py)",
                      {}, "name the host files, or a folder that holds them");
  }
  return found;
}

}  // namespace

Expected<std::vector<SourceFile>> load_host_sources(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const auto& p : paths) {
    std::error_code ec;
    if (!fs::is_directory(p, ec)) {
      files.push_back(p);  // load_text_file says what is wrong with it, if anything
      continue;
    }
    auto found = walk(p);
    if (!found) return found.error();
    files.insert(files.end(), found->begin(), found->end());
  }
  std::set<std::string> seen;
  std::vector<SourceFile> out;
  for (const auto& f : files) {
    std::error_code ec;
    std::string key = fs::weakly_canonical(f, ec).string();
    if (ec) key = f;
    if (!seen.insert(key).second) continue;  // named twice, or as a file and inside its folder
    auto file = load_text_file(f, "host source", SourceLimits{4u << 20, /*allow_empty=*/true});
    if (!file) return file.error();
    out.push_back(std::move(*file));
  }
  return out;
}

}  // namespace fiatlux::hostlint

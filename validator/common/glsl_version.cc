#include "common/glsl_version.h"

#include <regex>

namespace fiatlux {

const char* glsl_profile_name(GlslProfile p) {
  switch (p) {
    case GlslProfile::Core: return "core";
    case GlslProfile::Compatibility: return "compatibility";
    case GlslProfile::ES: return "es";
  }
  return "?";
}

bool is_es_version(int number) {
  return number == 100 || number == 300 || number == 310 || number == 320;
}

bool is_desktop_version(int number) {
  switch (number) {
    case 110:
    case 120:
    case 130:
    case 140:
    case 150:
    case 330:
    case 400:
    case 410:
    case 420:
    case 430:
    case 440:
    case 450:
    case 460: return true;
    default: return false;
  }
}

GlslProfile profile_of(int number, const std::string& word) {
  if (word == "es" || is_es_version(number)) return GlslProfile::ES;  // no desktop 100 or 300
  if (word == "compatibility") return GlslProfile::Compatibility;
  if (word == "core") return GlslProfile::Core;
  // No word: GLSL before 1.40 has no profiles and is legacy; 1.50 and later default to core.
  return number < 140 ? GlslProfile::Compatibility : GlslProfile::Core;
}

std::string version_line(int number, GlslProfile profile) {
  std::string line = "#version " + std::to_string(number);
  if (profile == GlslProfile::ES) return number == 100 ? line : line + " es";
  if (number < 140) return line;
  return line + (profile == GlslProfile::Core ? " core" : " compatibility");
}

namespace {

// The #version line as it stands in file.text.
VersionLine version_in_text(const SourceFile& file) {
  static const std::regex re(R"(^[ \t]*#[ \t]*version[ \t]+(\d+)(?:[ \t]+(\w+))?)");
  VersionLine v;
  int line = 0;
  size_t start = 0;
  while (start < file.text.size()) {
    ++line;
    size_t end = file.text.find('\n', start);
    std::string l =
        file.text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    std::smatch m;
    if (std::regex_search(l, m, re)) {
      try {
        v.number = std::stoi(m[1]);
      } catch (...) {
        v.number = -1;
      }
      v.profile = m[2];
      v.where = Location{file.path, line, static_cast<int>(l.find('#')) + 1};
      return v;
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  v.where = Location{file.path, 1, 1};
  return v;
}

}  // namespace

VersionLine find_version(const SourceFile& file) {
  VersionLine v = version_in_text(file);
  if (v.number != 0 && v.where.line == 1 && file.version_at.known()) v.where = file.version_at;
  return v;
}

void hoist_version(SourceFile& file) {
  const VersionLine v = version_in_text(file);
  if (v.number == 0 || v.where.line == 1 || file.version_at.known()) return;
  const size_t hash = file.text.find('#');
  if (hash == std::string::npos ||
      file.text.find_first_not_of(" \t\r\n") != hash)  // something else comes first
    return;
  size_t end = file.text.find('\n', hash);
  if (end == std::string::npos) end = file.text.size();
  const std::string line = file.text.substr(hash, end - hash);
  std::string rest = file.text;
  for (size_t i = hash; i < end; ++i) rest[i] = ' ';
  // The version line first; the first line's own text (blank up to the version) dropped to keep
  // the count of lines: line 1 of the original held nothing but white space.
  const size_t first_end = rest.find('\n');
  file.version_at = v.where;
  file.text = line + rest.substr(first_end == std::string::npos ? rest.size() : first_end);
}

std::string define_lines(const SourceFile& file) {
  std::string out;
  for (const auto& d : file.defines) out += "#define " + d.name + " " + d.value + "\n";
  return out;
}

std::string text_with_defines(const SourceFile& file) {
  if (file.defines.empty()) return file.text;
  const VersionLine v = version_in_text(file);
  size_t after = 0;  // where the defines go: after the #version line's newline
  int next_line = 1;
  if (v.number != 0) {
    size_t at = 0;
    for (int l = 1; l < v.where.line && at != std::string::npos; ++l) {
      at = file.text.find('\n', at);
      if (at != std::string::npos) ++at;
    }
    const size_t end = at == std::string::npos ? std::string::npos : file.text.find('\n', at);
    if (end == std::string::npos) return file.text + "\n" + define_lines(file);
    after = end + 1;
    next_line = v.where.line + 1;
  }
  // "#line N": GLSL 3.30 and ES 3.00 number the next line N; earlier versions N + 1.
  const bool next_is_n = v.number >= 330 || v.number == 300 || v.number == 310 || v.number == 320;
  const int n = next_is_n ? next_line : next_line - 1;
  return file.text.substr(0, after) + define_lines(file) + "#line " + std::to_string(n) + "\n" +
         file.text.substr(after);
}

}  // namespace fiatlux

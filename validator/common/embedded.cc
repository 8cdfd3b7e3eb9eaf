#include "common/embedded.h"

#include "common/glsl_version.h"

#include <cctype>
#include <regex>
#include <vector>

namespace fiatlux {
namespace {

struct Range {
  size_t begin = 0, end = 0;  // the literal's content, without its delimiters
};

Location location_at(const SourceFile& file, size_t offset) {
  int line = 1, column = 1;
  for (size_t i = 0; i < offset && i < file.text.size(); ++i) {
    if (file.text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return Location{file.path, line, column};
}

// The file with everything outside [r.begin, r.end) blanked, newlines kept.
std::string only(const std::string& text, const Range& r) {
  std::string out = text;
  for (size_t i = 0; i < out.size(); ++i)
    if ((i < r.begin || i >= r.end) && out[i] != '\n') out[i] = ' ';
  return out;
}

// The top-level template literals of JavaScript or TypeScript source, skipping comments and
// quoted strings; `interpolation[k]` is the offset of the first `${` in literal k (npos: none).
std::vector<Range> template_literals(const std::string& t, std::vector<size_t>& interpolation) {
  std::vector<Range> out;
  size_t i = 0;
  const size_t n = t.size();
  while (i < n) {
    const char c = t[i];
    if (c == '/' && i + 1 < n && t[i + 1] == '/') {
      while (i < n && t[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < n && t[i + 1] == '*') {
      const size_t e = t.find("*/", i + 2);
      i = e == std::string::npos ? n : e + 2;
    } else if (c == '\'' || c == '"') {
      for (++i; i < n && t[i] != c && t[i] != '\n'; ++i)
        if (t[i] == '\\') ++i;
      ++i;
    } else if (c == '`') {
      Range r{i + 1, i + 1};
      size_t first_interp = std::string::npos;
      int depth = 0;  // inside ${ ... }: braces, skipped as code
      for (++i; i < n; ++i) {
        if (depth == 0 && t[i] == '\\') {
          ++i;
        } else if (depth == 0 && t[i] == '`') {
          break;
        } else if (depth == 0 && t[i] == '$' && i + 1 < n && t[i + 1] == '{') {
          if (first_interp == std::string::npos) first_interp = i;
          depth = 1;
          ++i;
        } else if (depth > 0 && t[i] == '{') {
          ++depth;
        } else if (depth > 0 && t[i] == '}') {
          --depth;
        }
      }
      r.end = std::min(i, n);
      out.push_back(r);
      interpolation.push_back(first_interp);
      ++i;
    } else {
      ++i;
    }
  }
  return out;
}

bool holds(const std::string& t, const Range& r, const char* what) {
  const size_t at = t.find(what, r.begin);
  return at != std::string::npos && at < r.end;
}

struct Found {
  std::vector<Range> vertex, fragment;
};

Expected<StagePair> pick(const SourceFile& file, const Found& f, const std::string& where_from,
                         const std::string& how) {
  auto lines_of = [&](const std::vector<Range>& rs) {
    std::string s;
    for (const auto& r : rs)
      s += (s.empty() ? "" : ", ") + std::to_string(location_at(file, r.begin).line);
    return s;
  };
  if (f.vertex.size() == 1 && f.fragment.size() == 1) {
    StagePair out{{file.path, only(file.text, f.vertex[0])},
                  {file.path, only(file.text, f.fragment[0])}};
    hoist_version(out.vertex);
    hoist_version(out.fragment);
    return out;
  }
  const bool many = f.vertex.size() > 1 || f.fragment.size() > 1;
  const char* stage = f.vertex.size() != 1 ? "vertex" : "fragment";
  const auto& rs = f.vertex.size() != 1 ? f.vertex : f.fragment;
  return make_error(ErrorKind::Input,
                    many ? std::string("more than one ") + stage + " shader in " + where_from +
                               " (at lines " + lines_of(rs) + ")"
                         : std::string("no ") + stage + " shader in " + where_from,
                    many ? location_at(file, rs[1].begin) : Location{file.path, 1, 1}, how);
}

Expected<StagePair> from_js(const SourceFile& file) {
  std::vector<size_t> interp;
  const auto literals = template_literals(file.text, interp);
  Found f;
  for (size_t k = 0; k < literals.size(); ++k) {
    const Range& r = literals[k];
    const bool shader = holds(file.text, r, "#version") || holds(file.text, r, "gl_Position") ||
                        holds(file.text, r, "gl_FragColor") || holds(file.text, r, "void main");
    if (!shader) continue;
    if (interp[k] != std::string::npos)
      return make_error(ErrorKind::Input,
                        "this shader's template literal interpolates `${...}`: fiatlux reads the "
                        "GLSL as written, not as the script builds it",
                        location_at(file, interp[k]),
                        "write the value into the shader, or name it with --define NAME=VALUE "
                        "(the spec's \"defines\") and use the macro");
    (holds(file.text, r, "gl_Position") ? f.vertex : f.fragment).push_back(r);
  }
  return pick(file, f, "the script's template literals",
              "keep one vertex shader (writing gl_Position) and one fragment shader per file, "
              "each in a template literal (`...`)");
}

Expected<StagePair> from_html(const SourceFile& file) {
  static const std::regex open(
      R"(<script\b[^>]*\btype\s*=\s*["']x-shader/x-(vertex|fragment)["'][^>]*>)",
      std::regex::icase);
  Found f;
  const std::string& t = file.text;
  for (auto it = std::sregex_iterator(t.begin(), t.end(), open); it != std::sregex_iterator();
       ++it) {
    const size_t begin = static_cast<size_t>(it->position(0) + it->length(0));
    size_t end = t.find("</script", begin);
    if (end == std::string::npos) end = t.size();
    ((*it)[1].str() == "vertex" ? f.vertex : f.fragment).push_back(Range{begin, end});
  }
  return pick(file, f, "the page's <script type=\"x-shader/x-...\"> elements",
              "give the page one <script type=\"x-shader/x-vertex\"> and one "
              "<script type=\"x-shader/x-fragment\">");
}

}  // namespace

bool is_extract_kind(const std::string& from) { return from == "js" || from == "html"; }

Expected<StagePair> extract_stages(const SourceFile& file, const std::string& from) {
  if (from == "js") return from_js(file);
  if (from == "html") return from_html(file);
  return make_error(ErrorKind::Usage, "--extract " + from + ": unknown source kind", {},
                    "use --extract js (JavaScript or TypeScript) or --extract html");
}

StageMacros stage_macros(const SourceFile& file) {
  static const std::regex test(
      R"(#\s*(?:ifn?def\s+(\w+)|(?:el)?if\b[^\n]*\bdefined\s*\(?\s*(\w+)))");
  StageMacros out;
  for (auto it = std::sregex_iterator(file.text.begin(), file.text.end(), test);
       it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1].matched ? (*it)[1].str() : (*it)[2].str();
    for (const char* v : {"VERTEX", "VERTEX_SHADER", "_VERTEX_", "VERT", "VERTEX_STAGE"})
      if (name == v && out.vertex.empty()) out.vertex = name;
    for (const char* fr : {"FRAGMENT", "FRAGMENT_SHADER", "_FRAGMENT_", "FRAG", "FRAGMENT_STAGE",
                           "PIXEL", "PIXEL_SHADER"})
      if (name == fr && out.fragment.empty()) out.fragment = name;
  }
  return out;
}

Expected<StagePair> stages_of_file(const SourceFile& file, const std::string& from) {
  if (!from.empty()) return extract_stages(file, from);
  if (const StageMacros macros = stage_macros(file); !has_stage_markers(file) && macros.found())
    return split_by_macros(file, macros);
  return split_stages(file);
}

StagePair split_by_macros(const SourceFile& file, const StageMacros& macros) {
  StagePair out{file, file};
  out.vertex.defines.push_back({macros.vertex, "1"});
  out.fragment.defines.push_back({macros.fragment, "1"});
  return out;
}

}  // namespace fiatlux

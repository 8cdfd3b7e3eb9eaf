#include "common/stages.h"

#include "common/glsl_version.h"

#include <cctype>
#include <optional>
#include <utility>
#include <vector>

namespace fiatlux {
namespace {

enum class Stage { Shared, Vertex, Fragment };

struct Marker {
  std::string keyword;  // "#shader" or "#type"
  std::string stage;    // the word after it
  int column = 0;       // 1-based column of the stage word
};

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// A line `  #shader vertex` (or `# shader`, `#type`): its keyword and the word after it.
std::optional<Marker> marker_of(const std::string& line) {
  size_t i = 0;
  while (i < line.size() && blank(line[i])) ++i;
  if (i >= line.size() || line[i] != '#') return std::nullopt;
  ++i;
  while (i < line.size() && blank(line[i])) ++i;
  size_t start = i;
  while (i < line.size() && std::isalpha(static_cast<unsigned char>(line[i]))) ++i;
  const std::string keyword = line.substr(start, i - start);
  if (keyword != "shader" && keyword != "type") return std::nullopt;
  while (i < line.size() && blank(line[i])) ++i;
  Marker m;
  m.keyword = "#" + keyword;
  m.column = static_cast<int>(i) + 1;
  start = i;
  while (i < line.size() && !blank(line[i])) ++i;
  m.stage = line.substr(start, i - start);
  return m;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      out.push_back(text.substr(start));
      break;
    }
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace

bool has_stage_markers(const SourceFile& file) {
  for (const auto& line : lines_of(file.text))
    if (marker_of(line)) return true;
  return false;
}

Expected<StagePair> split_stages(const SourceFile& file) {
  const std::vector<std::string> lines = lines_of(file.text);
  std::vector<Stage> owner(lines.size(), Stage::Shared);
  std::vector<bool> is_marker(lines.size(), false);
  std::optional<Location> seen_vertex, seen_fragment;
  Stage current = Stage::Shared;
  for (size_t i = 0; i < lines.size(); ++i) {
    const auto m = marker_of(lines[i]);
    if (m) {
      const Location at{file.path, static_cast<int>(i) + 1, m->column};
      std::optional<Location>* seen = nullptr;
      if (m->stage == "vertex") current = Stage::Vertex, seen = &seen_vertex;
      else if (m->stage == "fragment" || m->stage == "pixel")
        current = Stage::Fragment, seen = &seen_fragment;
      else
        return make_error(ErrorKind::Input,
                          "unknown stage '" + m->stage + "' after " + m->keyword +
                              ": fiatlux checks a vertex and a fragment stage",
                          at,
                          "mark the stages `" + m->keyword + " vertex` and `" + m->keyword +
                              " fragment`, or give the two stages as two files");
      if (*seen)
        return make_error(ErrorKind::Input,
                          "a second " + m->stage + " stage (the first is at line " +
                              std::to_string((*seen)->line) + ")",
                          at, "keep one vertex and one fragment stage in the file");
      *seen = at;
      is_marker[i] = true;
    }
    owner[i] = current;
  }
  if (!seen_vertex && !seen_fragment)
    return make_error(ErrorKind::Usage,
                      "'" + file.path +
                          "' is one file with no `#shader vertex` / `#shader fragment` "
                          "lines",
                      Location{file.path},
                      "give the vertex and the fragment shader as two files, or mark each stage "
                      "in the one file with `#shader vertex` and `#shader fragment`");
  if (!seen_vertex || !seen_fragment)
    return make_error(
        ErrorKind::Input,
        std::string("the file has no ") + (seen_vertex ? "fragment" : "vertex") + " stage",
        *(seen_vertex ? seen_vertex : seen_fragment),
        std::string("add a `#shader ") + (seen_vertex ? "fragment" : "vertex") +
            "` line before that stage's source");
  StagePair out{{file.path, ""}, {file.path, ""}};
  for (size_t i = 0; i < lines.size(); ++i) {
    const bool last = i + 1 == lines.size();
    for (auto [stage, text] : {std::pair{Stage::Vertex, &out.vertex.text},
                               std::pair{Stage::Fragment, &out.fragment.text}}) {
      const bool mine = !is_marker[i] && (owner[i] == Stage::Shared || owner[i] == stage);
      if (mine) *text += lines[i];
      if (!last) *text += '\n';
    }
  }
  hoist_version(out.vertex);
  hoist_version(out.fragment);
  return out;
}

}  // namespace fiatlux

// Combined shader files (common/stages.h): each stage keeps every line at its own number.
#include <gtest/gtest.h>

#include "common/stages.h"

namespace fiatlux {
namespace {

int count_lines(const std::string& s) {
  int n = 1;
  for (char c : s) n += c == '\n';
  return n;
}

std::string line(const std::string& text, int number) {
  size_t start = 0;
  for (int i = 1; i < number; ++i) start = text.find('\n', start) + 1;
  return text.substr(start, text.find('\n', start) - start);
}

TEST(Stages, SplitsAtTheMarkersKeepingLineNumbers) {
  const SourceFile f{
      "both.shader",
      "// shared comment\n#shader vertex\n#version 330 core\nvoid main() {}\n"
      "  #shader   fragment\n#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1); }\n"};
  auto s = split_stages(f);
  ASSERT_TRUE(s.ok()) << s.error().format();
  EXPECT_EQ(s->vertex.path, "both.shader");
  EXPECT_EQ(s->fragment.path, "both.shader");
  EXPECT_EQ(count_lines(s->vertex.text), count_lines(f.text));
  EXPECT_EQ(count_lines(s->fragment.text), count_lines(f.text));
  EXPECT_EQ(line(s->vertex.text, 1), "// shared comment");  // before the first marker: both
  EXPECT_EQ(line(s->fragment.text, 1), "// shared comment");
  EXPECT_EQ(line(s->vertex.text, 2), "");  // the marker itself
  EXPECT_EQ(line(s->vertex.text, 3), "#version 330 core");
  EXPECT_EQ(line(s->vertex.text, 7), "");  // the fragment's lines are blank in the vertex stage
  EXPECT_EQ(line(s->fragment.text, 4), "");
  EXPECT_EQ(line(s->fragment.text, 7), "out vec4 c;");
}

TEST(Stages, TypeMarkersAndPixelAreAccepted) {
  auto s = split_stages({"h.glsl", "#type vertex\nA\n#type pixel\nB\n"});
  ASSERT_TRUE(s.ok()) << s.error().format();
  EXPECT_EQ(s->vertex.text, "\nA\n\n\n");
  EXPECT_EQ(s->fragment.text, "\n\n\nB\n");
  EXPECT_TRUE(has_stage_markers({"h.glsl", "#type vertex\n"}));
  EXPECT_FALSE(has_stage_markers({"h.glsl", "#version 330\n#define shader 1\n"}));
}

TEST(Stages, BadFilesAreErrorsAtTheMarker) {
  auto geometry = split_stages({"g.shader", "#shader vertex\nA\n#shader geometry\nB\n"});
  ASSERT_FALSE(geometry.ok());
  EXPECT_EQ(geometry.error().where.line, 3);
  EXPECT_EQ(geometry.error().where.column, 9);
  EXPECT_NE(geometry.error().message.find("unknown stage 'geometry'"), std::string::npos);

  auto twice = split_stages({"t.shader", "#shader vertex\n#shader fragment\n#shader vertex\n"});
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error().where.line, 3);
  EXPECT_NE(twice.error().message.find("first is at line 1"), std::string::npos);

  auto one = split_stages({"o.shader", "#shader vertex\nvoid main() {}\n"});
  ASSERT_FALSE(one.ok());
  EXPECT_NE(one.error().message.find("no fragment stage"), std::string::npos);
  EXPECT_FALSE(one.error().hint.empty());

  auto none = split_stages({"n.frag", "void main() {}\n"});
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind, ErrorKind::Usage);
}

}  // namespace
}  // namespace fiatlux

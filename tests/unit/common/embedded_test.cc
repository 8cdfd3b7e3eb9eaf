#include "common/embedded.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/glsl_version.h"

namespace fiatlux {
namespace {

// The column of `needle`'s first character on its line, and the line, in `text`.
std::pair<int, int> line_col(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  int line = 1;
  size_t start = 0;
  for (size_t i = 0; i < at; ++i)
    if (text[i] == '\n') ++line, start = i + 1;
  return {line, static_cast<int>(at - start) + 1};
}

TEST(Embedded, TemplateLiteralsKeepEveryLineAndColumn) {
  const SourceFile js{"app.js",
                      "const note = '`#version` in quotes';  // `gl_Position` in a comment\n"
                      "const vs = `#version 300 es\n"
                      "in vec4 p;\n"
                      "void main() { gl_Position = p; }`;\n"
                      "/* `void main` */ const fs = `#version 300 es\n"
                      "precision highp float; out vec4 c; void main() { c = vec4(1.0); }`;\n"};
  auto s = extract_stages(js, "js");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->vertex.path, "app.js");
  // GLSL ES wants #version first: it moves to line 1, and says where it stands in the script.
  EXPECT_EQ(line_col(s->vertex.text, "#version"), std::make_pair(1, 1));
  EXPECT_EQ(find_version(s->vertex).where.str(), "app.js:2:13");
  EXPECT_EQ(line_col(js.text, "#version 300 es\nin"), std::make_pair(2, 13));
  EXPECT_EQ(line_col(s->vertex.text, "gl_Position"), std::make_pair(4, 15));  // every other line
  EXPECT_EQ(std::count(s->vertex.text.begin(), s->vertex.text.end(), '\n'),
            std::count(js.text.begin(), js.text.end(), '\n'));
  EXPECT_EQ(s->vertex.text.find("precision"), std::string::npos);
  EXPECT_EQ(line_col(s->fragment.text, "precision"), std::make_pair(6, 1));
  EXPECT_EQ(s->fragment.text.find("gl_Position"), std::string::npos);
  EXPECT_EQ(s->fragment.text.find("const"), std::string::npos);  // the script is blanked
}

TEST(Embedded, InterpolationAndAmbiguityAreErrorsAtTheirPlace) {
  auto interp = extract_stages(
      SourceFile{"a.ts", "const vs = `#version 300 es\nuniform vec3 l[${n}];\n`;\n"}, "js");
  ASSERT_FALSE(interp);
  EXPECT_EQ(interp.error().kind, ErrorKind::Input);
  EXPECT_EQ(interp.error().where.str(), "a.ts:2:16");
  auto two = extract_stages(SourceFile{"b.js",
                                       "a = `void main() { gl_Position = vec4(0.0); }`;\n"
                                       "b = `void main() { gl_Position = vec4(1.0); }`;\n"
                                       "c = `void main() { gl_FragColor = vec4(1.0); }`;\n"},
                            "js");
  ASSERT_FALSE(two);
  EXPECT_NE(two.error().message.find("more than one vertex shader"), std::string::npos);
  EXPECT_EQ(two.error().where.line, 2);
  auto none = extract_stages(SourceFile{"c.js", "let x = `hello`;\n"}, "js");
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("no vertex shader"), std::string::npos);
}

TEST(Embedded, HtmlScriptElements) {
  const SourceFile page{"index.html",
                        "<html><head>\n"
                        "<script type=\"x-shader/x-vertex\" id=\"vs\">\n"
                        "attribute vec4 p; void main() { gl_Position = p; }\n"
                        "</script>\n"
                        "<SCRIPT id='fs' type='x-shader/x-fragment'>precision mediump float;\n"
                        "void main() { gl_FragColor = vec4(1.0); }</SCRIPT>\n"
                        "<script src=\"main.js\"></script>\n"};
  auto s = extract_stages(page, "html");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(line_col(s->vertex.text, "attribute"), std::make_pair(3, 1));
  EXPECT_EQ(s->vertex.text.find("script"), std::string::npos);
  EXPECT_EQ(line_col(s->fragment.text, "precision"), std::make_pair(5, 44));
  EXPECT_EQ(s->fragment.text.find("attribute"), std::string::npos);
}

TEST(Embedded, StageMacrosCompileOneFileTwice) {
  const SourceFile f{"both.glsl",
                     "#version 330 core\n#ifdef VERTEX_SHADER\nvoid main() {}\n#endif\n"
                     "#if defined(FRAGMENT_SHADER)\nout vec4 c; void main() {}\n#endif\n"};
  const StageMacros m = stage_macros(f);
  ASSERT_TRUE(m.found());
  EXPECT_EQ(m.vertex, "VERTEX_SHADER");
  EXPECT_EQ(m.fragment, "FRAGMENT_SHADER");
  const StagePair p = split_by_macros(f, m);
  EXPECT_EQ(p.vertex.text, f.text);
  ASSERT_EQ(p.vertex.defines.size(), 1u);
  EXPECT_EQ(p.vertex.defines[0].name, "VERTEX_SHADER");
  EXPECT_EQ(p.fragment.defines[0].name, "FRAGMENT_SHADER");
  EXPECT_FALSE(stage_macros(SourceFile{"x.frag", "#ifdef USE_FOG\n#endif\n"}).found());
}

}  // namespace
}  // namespace fiatlux

// The host-source tokenizer: kinds, spellings, decoded literals and line:col positions.
#include "hostlint/internal/lexer.h"

#include <gtest/gtest.h>

#include "hostlint/internal/preprocess.h"

namespace fiatlux::hostlint {
namespace {

// "kind:text@line:col" for each token, space-separated; kinds I N S C P.
std::string dump(const std::vector<Token>& tokens) {
  std::string out;
  for (const auto& t : tokens) {
    const char* kind = t.kind == TokenKind::Identifier ? "I"
                       : t.kind == TokenKind::Number   ? "N"
                       : t.kind == TokenKind::String   ? "S"
                       : t.kind == TokenKind::Char     ? "C"
                                                       : "P";
    if (!out.empty()) out += ' ';
    out += std::string(kind) + ":" + t.text + "@" + std::to_string(t.line) + ":" +
           std::to_string(t.column);
  }
  return out;
}
std::string lex(std::string_view text) { return dump(tokenize(text)); }

TEST(Lexer, TokensAndPositions) {
  EXPECT_EQ(lex("GLint loc = glGetUniformLocation(p, \"dirLight.on\");"),
            "I:GLint@1:1 I:loc@1:7 P:=@1:11 I:glGetUniformLocation@1:13 P:(@1:33 I:p@1:34 "
            "P:,@1:35 S:dirLight.on@1:37 P:)@1:50 P:;@1:51");
}

TEST(Lexer, ColumnsCountBytesAndTabsAsOne) {
  EXPECT_EQ(lex("\tx\n  // é\n\"é\" y"), "I:x@1:2 S:é@3:1 I:y@3:6");
}

TEST(Lexer, LongestPunctuatorAndNumbers) {
  EXPECT_EQ(lex("a<<=b->*c::d 1'000 0x1Fu 1.5e+3f .5"),
            "I:a@1:1 P:<<=@1:2 I:b@1:5 P:->*@1:6 I:c@1:9 P:::@1:10 I:d@1:12 N:1'000@1:14 "
            "N:0x1Fu@1:20 N:1.5e+3f@1:26 N:.5@1:34");
}

TEST(Lexer, CommentsVanish) {
  EXPECT_EQ(lex("a // \"not\" a string\n/* b\n \"c\" */ d /**/e"), "I:a@1:1 I:d@3:9 I:e@3:15");
}

TEST(Lexer, StringEscapesPrefixesAndSuffixes) {
  auto t = tokenize(R"(u8"a\"b\x41\101\n" L'x' "dirLight"s)");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].text, "a\"bAA\n");
  EXPECT_EQ(t[0].prefix, "u8");
  EXPECT_EQ(t[1].kind, TokenKind::Char);
  EXPECT_EQ(t[1].prefix, "L");
  EXPECT_EQ(t[2].text, "dirLight");
  EXPECT_EQ(t[2].suffix, "s");
  EXPECT_EQ(t[2].column, 25);
}

TEST(Lexer, RawStrings) {
  auto t = tokenize(
      "x = R\"(dir\\n // not a comment)\";\n"
      "y = R\"gl(a)\" b)gl\" z;\n"
      "w = u8R\"(two\nlines)\" v;");
  EXPECT_EQ(dump(t),
            "I:x@1:1 P:=@1:3 S:dir\\n // not a comment@1:5 P:;@1:32 I:y@2:1 P:=@2:3 "
            "S:a)\" b@2:5 I:z@2:20 P:;@2:21 I:w@3:1 P:=@3:3 S:two\nlines@3:5 I:v@4:9 P:;@4:10");
  EXPECT_TRUE(t[2].is_raw());
  EXPECT_EQ(t[11].prefix, "u8R");
}

TEST(Lexer, RawStringsKeepSplices) {
  auto t = tokenize("R\"(a\\\nb)\" c");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].text, "a\\\nb");
  EXPECT_EQ(t[1].line, 2);
  EXPECT_EQ(t[1].column, 5);
}

TEST(Lexer, LineContinuationsSplice) {
  // An identifier, a string and a comment each continued on the next line.
  EXPECT_EQ(lex("glGetUni\\\nformLocation(p, \"dir\\\nLight.on\"); // x \\\ny\nz"),
            "I:glGetUniformLocation@1:1 P:(@2:13 I:p@2:14 P:,@2:15 S:dirLight.on@2:17 "
            "P:)@3:10 P:;@3:11 I:z@5:1");
}

TEST(Lexer, SplicedDirectiveIsOneLogicalLine) {
  auto t = tokenize("#define NAME \\\r\n  \"dirLight\"\nNAME");
  ASSERT_EQ(t.size(), 5u);  // # define NAME "dirLight" NAME
  EXPECT_TRUE(t[0].starts_line);
  EXPECT_FALSE(t[3].starts_line);
  EXPECT_EQ(t[3].logical_line, t[0].logical_line);
  EXPECT_EQ(t[3].line, 2);
  EXPECT_EQ(t[3].column, 3);
  EXPECT_TRUE(t[4].starts_line);
  EXPECT_NE(t[4].logical_line, t[0].logical_line);
}

TEST(Lexer, UnterminatedLiteralsEndWithTheLine) {
  EXPECT_EQ(lex("\"abc\nnext 'x\n/* never closed"), "S:abc@1:1 I:next@2:1 C:x@2:6");
}

TEST(Lexer, CrLfLineEnds) { EXPECT_EQ(lex("a\r\n b\r\n"), "I:a@1:1 I:b@2:2"); }

TEST(Preprocess, DisabledBranchesAreDropped) {
  auto t =
      preprocess(tokenize("#if 0\na\n#elif 1\nb\n#else\nc\n#endif\n"
                          "#if 1\nd\n#else\ne\n#endif\n"
                          "#ifdef _WIN32\nf\n#else\ng\n#endif\n"
                          "#define ON 1\n#ifndef ON\nh\n#endif\n"
                          "#if 0\n#if 1\ni\n#endif\nj\n#endif\nk"));
  EXPECT_EQ(dump(t), "I:b@4:1 I:d@9:1 I:f@14:1 I:g@16:1 I:k@28:1");
}

TEST(Preprocess, ObjectLikeDefinesExpandAtTheirUse) {
  auto t =
      preprocess(tokenize("#define LIGHT \"dirLight\"\n#define ON LIGHT \".on\"\n"
                          "#define F(x) x\n#define EMPTY\n"
                          "  f(ON, F(1)) EMPTY;\n#undef LIGHT\nLIGHT"));
  EXPECT_EQ(dump(t),
            "I:f@5:3 P:(@5:4 S:dirLight@5:5 S:.on@5:5 P:,@5:7 I:F@5:9 P:(@5:10 N:1@5:11 "
            "P:)@5:12 P:)@5:13 P:;@5:20 I:LIGHT@7:1");
}

TEST(Preprocess, DefinesInDisabledCodeDoNotCount) {
  auto t = preprocess(tokenize("#if 0\n#define N \"a\"\n#endif\nN"));
  EXPECT_EQ(dump(t), "I:N@4:1");
}

TEST(Preprocess, HashInsideALineIsNotADirective) {
  auto t = preprocess(tokenize("a # b\n  # define X 1\nX"));
  EXPECT_EQ(dump(t), "I:a@1:1 P:#@1:3 I:b@1:5 N:1@3:1");
}

}  // namespace
}  // namespace fiatlux::hostlint

namespace fiatlux::hostlint {
namespace {

std::string lex_as(HostLanguage lang, std::string_view text) {
  return dump(tokenize_script(lang, text));
}

TEST(ScriptLexer, LanguageByExtension) {
  EXPECT_EQ(language_of("src/scene.rs"), HostLanguage::Rust);
  EXPECT_EQ(language_of("a/b.TS"), HostLanguage::JavaScript);
  EXPECT_EQ(language_of("viewer.py"), HostLanguage::Python);
  EXPECT_EQ(language_of("Shader.h"), HostLanguage::Cpp);
}

TEST(ScriptLexer, RustStringsAndGlCalls) {
  EXPECT_EQ(
      lex_as(HostLanguage::Rust, "gl::GetUniformLocation(p, c\"eye\".as_ptr()); // x\nr#\"a\"b\"#"),
      "I:gl@1:1 P:::@1:3 I:glGetUniformLocation@1:5 P:(@1:23 I:p@1:24 P:,@1:25 S:eye@1:27 "
      "P:)@1:42 P:;@1:43 S:a\"b@2:1");
  // CString::new(x).unwrap() is the string x; format! is format; a lifetime is not a literal.
  EXPECT_EQ(lex_as(HostLanguage::Rust, "CString::new(format!(\"l[{}]\", i)).unwrap() 'a"),
            "I:CString@1:1 P:::@1:8 I:string@1:10 P:(@1:13 I:format@1:14 P:(@1:21 S:l[{}]@1:22 "
            "P:,@1:29 I:i@1:31 P:)@1:32 P:)@1:33 I:a@1:45");
}

TEST(ScriptLexer, JavaScriptTemplatesAndWebGl) {
  EXPECT_EQ(lex_as(HostLanguage::JavaScript, "gl.uniform1f(l, `p[${i}].on`) /* c */"),
            "I:gl@1:1 P:.@1:3 I:glUniform1f@1:4 P:(@1:13 I:l@1:14 P:,@1:15 P:(@1:17 S:p[@1:17 "
            "P:+@1:17 I:i@1:17 P:+@1:17 S:].on@1:17 P:)@1:17 P:)@1:29");
  EXPECT_EQ(
      lex_as(HostLanguage::JavaScript, "uniforms: { eye: { value: e }, 'a.b': { value: 1 } }"),
      "I:uniforms@1:1 P::@1:9 P:(@1:11 I:ShaderMaterial.uniforms@1:13 P:(@1:13 S:eye@1:13 "
      "P:)@1:13 P:,@1:32 I:ShaderMaterial.uniforms@1:32 P:(@1:32 S:a.b@1:32 P:)@1:32 "
      "P:)@1:52");
}

TEST(ScriptLexer, PythonBlocksAndStrings) {
  EXPECT_EQ(lex_as(HostLanguage::Python, "def f(self):\n    x = f\"a{i}\"  # c\ny = '''q'''\n"),
            "I:def@1:1 I:f@1:5 P:(@1:6 I:self@1:7 P:)@1:11 P:{@2:5 I:x@2:5 P:=@2:7 P:(@2:9 "
            "S:a@2:9 P:+@2:9 I:i@2:9 P:+@2:9 S:@2:9 P:)@2:9 P:;@3:1 P:}@3:1 I:y@3:1 P:=@3:3 "
            "S:q@3:5 P:;@4:1");
  EXPECT_EQ(lex_as(HostLanguage::Python, "p[\"eye\"].value = 1"),
            "I:p@1:1 P:.@1:2 I:program[]@1:3 P:(@1:2 S:eye@1:3 P:)@1:8 P:.@1:9 I:value@1:10 "
            "P:=@1:16 N:1@1:18 P:;@1:19");
}

}  // namespace
}  // namespace fiatlux::hostlint

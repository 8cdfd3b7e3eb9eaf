// The scanner: which calls are lookups, the names it reads (and where), the sets it links to
// them, and the scopes that run every frame.
#include "hostlint/internal/scanner.h"

#include <gtest/gtest.h>

#include "hostlint/internal/gl_types.h"
#include "spec/spec.h"

namespace fiatlux::hostlint {
namespace {

HostScan scan(const std::string& text) {
  return scan_host(SourceFile{"host.cpp", text},
                   ScanOptions{spec::HostConventions{}.uniform_setters, {}});
}

// "R:name@line:col" per lookup (R resolved, P passthrough, U unresolved; * for an index).
std::string names(const HostScan& s) {
  std::string out;
  for (const auto& l : s.lookups) {
    const char* state = l.name.state == HostName::State::Resolved      ? "R"
                        : l.name.state == HostName::State::Passthrough ? "P"
                                                                       : "U";
    if (!out.empty()) out += ' ';
    out += std::string(state) + ":" + display_name(l.name.pattern) + "@" +
           std::to_string(l.where.line) + ":" + std::to_string(l.where.column);
  }
  return out;
}

TEST(Scanner, DirectLookupsOfEveryKind) {
  auto s = scan(
      "void f(GLuint p) {\n"
      "  GLint a = glGetUniformLocation(p, \"dirLight.on\");\n"
      "  GLint b = glGetAttribLocation(p, \"position\");\n"
      "  glBindAttribLocation(p, 1, \"normal\");\n"
      "}\n");
  EXPECT_EQ(names(s), "R:dirLight.on@2:37 R:position@3:36 R:normal@4:30");
  EXPECT_EQ(s.lookups[0].kind, LookupKind::Uniform);
  EXPECT_TRUE(s.lookups[0].gl_lookup);
  EXPECT_EQ(s.lookups[1].kind, LookupKind::Attribute);
  EXPECT_FALSE(s.lookups[2].gl_lookup);
}

TEST(Scanner, IndexedNamesBecomePatterns) {
  auto s = scan(
      "void f(Shader& sh, GLuint p) {\n"
      "  for (int i = 0; i < n; ++i) {\n"
      "    sh.setVec3(\"pointLights[\" + std::to_string(i) + \"].pos\", v);\n"
      "    sh.setVec3(std::format(\"pointLights[{}].ambient\", i), v);\n"
      "    char buf[32]; snprintf(buf, sizeof(buf), \"pointLights[%d].diffuse\", i);\n"
      "    glUniform1i(glGetUniformLocation(p, buf), 1);\n"
      "    std::stringstream ss; ss << \"pointLights[\" << i << \"].on\";\n"
      "    glUniform1i(glGetUniformLocation(p, ss.str().c_str()), 1);\n"
      "    sh.setFloat(QString(\"pointLights[%1].attenuation\").arg(i), 1.0f);\n"
      "    std::string base = \"spotLights[\" + std::to_string(i) + \"]\";\n"
      "    base += \".dir\";\n"
      "    sh.setVec3(base, v);\n"
      "  }\n"
      "}\n");
  EXPECT_EQ(names(s),
            "R:pointLights[*].pos@3:16 R:pointLights[*].ambient@4:16 "
            "R:pointLights[*].diffuse@6:41 R:pointLights[*].on@8:41 "
            "R:pointLights[*].attenuation@9:17 R:spotLights[*].dir@12:16");
}

TEST(Scanner, ConstantsDefinesAndStringVariables) {
  auto s = scan(
      "#define SPOT \"spotLight\"\n"
      "static const char kDir[] = \"dirLight\";\n"
      "constexpr std::string_view kOn = \".on\";\n"
      "void f(Shader& sh) {\n"
      "  sh.setBool(std::string(kDir) + kOn.data(), true);\n"
      "  sh.setFloat(SPOT \".cutoff\", c);\n"
      "  const std::string name(\"material.shininess\");\n"
      "  sh.setFloat(name, 32.0f);\n"
      "  sh.setVec3(\"eye\"s, e);\n"
      "}\n");
  EXPECT_EQ(names(s),
            "R:dirLight.on@5:14 R:spotLight.cutoff@6:15 R:material.shininess@8:15 R:eye@9:14");
}

TEST(Scanner, WrapperBodiesPassTheirParameterThrough) {
  auto s = scan(
      "class Shader {\n"
      " public:\n"
      "  void setVec3(const std::string& name, const glm::vec3& v) const {\n"
      "    glUniform3fv(glGetUniformLocation(ID, name.c_str()), 1, &v[0]);\n"
      "  }\n"
      "  void setFloat(const std::string& name, float v) const;\n"
      "};\n"
      "void Shader::setFloat(const std::string& name, float v) const {\n"
      "  glUniform1f(glGetUniformLocation(ID, name.c_str()), v);\n"
      "}\n"
      "void Light::bind(const std::string& prefix) {\n"
      "  glUniform1i(glGetUniformLocation(ID, (prefix + \".on\").c_str()), on);\n"
      "  glUniform1i(glGetUniformLocation(ID, member_.c_str()), on);\n"
      "}\n");
  EXPECT_EQ(names(s), "P:*@4:43 P:*@9:40 U:*.on@12:40 U:*@13:40");
  EXPECT_EQ(s.lookups[2].name.from, "parameter 'prefix'");
  EXPECT_EQ(s.lookups[3].name.from, "'member_'");
}

TEST(Scanner, LambdaParametersAreParameters) {
  auto s = scan(
      "void f(Shader& sh) {\n"
      "  auto set = [&](const std::string& n) { sh.setVec3(n, v); };\n"
      "  set(\"dirLight.dir\");\n"
      "}\n");
  EXPECT_EQ(names(s), "P:*@2:53");
}

TEST(Scanner, SetsAreLinkedToTheirLookup) {
  auto s = scan(
      "void Camera::init(GLuint p) { viewLoc_ = glGetUniformLocation(p, \"view\"); }\n"
      "void Camera::draw(GLuint p) {\n"
      "  GLint id = glGetUniformLocation(p, \"dirLight.on\");\n"
      "  glUniform1i(id, on);\n"
      "  glUniform3fv(glGetUniformLocation(p, \"dirLight.dir\"), 2, &d[0]);\n"
      "  glUniformMatrix4fv(this->viewLoc_, 1, GL_FALSE, &m[0][0]);\n"
      "  glProgramUniform1f(p, glGetUniformLocation(p, \"spotLight.cutoff\"), c);\n"
      "  sh.setFloat(\"spotLight.exponent\", e);\n"
      "  glUniform1f(locs[2], 1.0f);\n"
      "}\n");
  ASSERT_EQ(s.sets.size(), 6u);
  auto name_of = [&](const UniformSet& u) {
    return u.lookup < 0 ? std::string("?")
                        : display_name(s.lookups[static_cast<size_t>(u.lookup)].name.pattern);
  };
  EXPECT_EQ(name_of(s.sets[0]), "dirLight.on");
  EXPECT_EQ(s.sets[0].where.line, 4);
  EXPECT_EQ(s.sets[0].where.column, 3);
  EXPECT_EQ(name_of(s.sets[1]), "dirLight.dir");
  EXPECT_EQ(s.sets[1].count, 2);
  EXPECT_EQ(name_of(s.sets[2]), "view");
  EXPECT_EQ(name_of(s.sets[3]), "spotLight.cutoff");
  EXPECT_EQ(name_of(s.sets[4]), "spotLight.exponent");
  EXPECT_EQ(s.sets[4].via, "setFloat");
  EXPECT_EQ(name_of(s.sets[5]), "?");
}

TEST(Scanner, AWrapperGivenALocationIsNotALookup) {
  auto s = scan(
      "void f(QOpenGLShaderProgram& prog) {\n"
      "  int loc = prog.uniformLocation(\"eye\");\n"
      "  prog.setUniformValue(loc, eye);\n"
      "  prog.setUniformValue(name_, eye);\n"
      "}\n");
  EXPECT_EQ(names(s), "R:eye@2:34 U:*@4:24");
}

TEST(Scanner, DeclarationsAndCommentsAreNotLookups) {
  auto s = scan(
      "GLAPI GLint APIENTRY glGetUniformLocation(GLuint program, const GLchar* name);\n"
      "struct Shader { void setVec3(const char* name, float x) const; };\n"
      "// glGetUniformLocation(p, \"in.comment\");\n"
      "const char* doc = \"glGetUniformLocation(p, \\\"in.string\\\")\";\n"
      "#if 0\nvoid g() { glGetUniformLocation(p, \"disabled\"); }\n#endif\n");
  EXPECT_EQ(names(s), "");
}

TEST(Scanner, PerFrameScopes) {
  auto s = scan(
      "void Renderer::init(GLuint p) { a = glGetUniformLocation(p, \"model\"); }\n"
      "void Renderer::drawScene(GLuint p) { glGetUniformLocation(p, \"view\"); }\n"
      "int main() {\n"
      "  while (!glfwWindowShouldClose(w)) {\n"
      "    glGetUniformLocation(p, \"eye\");\n"
      "    glfwSwapBuffers(w);\n"
      "  }\n"
      "  for (int i = 0; i < 2; ++i) { glGetUniformLocation(p, \"dirLight.on\"); }\n"
      "}\n");
  ASSERT_EQ(s.frames.size(), 2u);
  EXPECT_EQ(s.frames[0].what, "'Renderer::drawScene' runs every frame (by its name)");
  EXPECT_EQ(s.frames[1].what, "the loop at 4:3 runs every frame (it calls glfwSwapBuffers)");
  ASSERT_EQ(s.lookups.size(), 4u);
  EXPECT_EQ(s.lookups[0].frame, -1);
  EXPECT_EQ(s.lookups[1].frame, 0);
  EXPECT_EQ(s.lookups[2].frame, 1);
  EXPECT_EQ(s.lookups[3].frame, -1);
}

TEST(Scanner, ConstructorInitializersAndClassBodies) {
  auto s = scan(
      "class Scene {\n"
      "  Scene(GLuint p) : prog_(p), loc_{glGetUniformLocation(p, \"eye\")} {\n"
      "    glGetUniformLocation(p, \"model\");\n"
      "  }\n"
      "  void render() { glGetUniformLocation(prog_, \"view\"); }\n"
      "};\n");
  EXPECT_EQ(names(s), "R:eye@2:60 R:model@3:29 R:view@5:47");
  ASSERT_EQ(s.frames.size(), 1u);
  EXPECT_EQ(s.frames[0].what, "'Scene::render' runs every frame (by its name)");
  ASSERT_EQ(s.lookups.size(), 3u);
  EXPECT_EQ(s.lookups[0].frame, -1);
  EXPECT_EQ(s.lookups[2].frame, 0);
}

TEST(Scanner, PerFrameNames) {
  for (const char* yes : {"draw", "render", "Scene::display", "paintGL", "onFrame",
                          "update_uniforms", "GLRender", "redraw"})
    EXPECT_TRUE(per_frame_name(yes)) << yes;
  for (const char* no : {"init", "bind", "createFramebuffer", "drawer", "setup", "Renderer"})
    EXPECT_FALSE(per_frame_name(no)) << no;
}

TEST(GlTypes, UniformCallsAndTheirFit) {
  auto v3 = parse_gl_uniform("glUniform3fv");
  ASSERT_TRUE(v3);
  EXPECT_TRUE(v3->takes_count);
  EXPECT_EQ(describe(*v3), "a vec3");
  EXPECT_EQ(describe(*parse_gl_uniform("glUniformMatrix2x3fv")), "a mat2x3");
  EXPECT_EQ(describe(*parse_gl_uniform("glProgramUniform1ui")), "a uint");
  EXPECT_FALSE(parse_gl_uniform("glUniformBlockBinding"));
  EXPECT_FALSE(parse_gl_uniform("glUniform5f"));
  auto type = [](const char* name) { return frontend::TypeInfo{name}; };
  EXPECT_TRUE(setter_fits(*v3, type("vec3")));
  EXPECT_FALSE(setter_fits(*parse_gl_uniform("glUniform1f"), type("vec3")));
  EXPECT_FALSE(setter_fits(*parse_gl_uniform("glUniformMatrix4fv"), type("vec3")));
  for (const char* b : {"glUniform1i", "glUniform1f", "glUniform1ui"})
    EXPECT_TRUE(setter_fits(*parse_gl_uniform(b), type("bool"))) << b;
  EXPECT_FALSE(setter_fits(*parse_gl_uniform("glUniform1d"), type("bool")));
  EXPECT_TRUE(setter_fits(*parse_gl_uniform("glUniform1i"), type("sampler2D")));
  EXPECT_FALSE(setter_fits(*parse_gl_uniform("glUniform1i"), type("float")));
  EXPECT_TRUE(setter_fits(*parse_gl_uniform("glUniform3iv"), type("ivec3")));
  EXPECT_EQ(gl_call_for("vec3"), "glUniform3fv (or glUniform3f)");
  EXPECT_EQ(gl_call_for("mat4"), "glUniformMatrix4fv");
  EXPECT_EQ(gl_call_for("bool"), "glUniform1i");
}

TEST(GlTypes, TypedWrappers) {
  EXPECT_EQ(describe(*parse_typed_setter("setVec3")), "a vec3");
  EXPECT_EQ(describe(*parse_typed_setter("setMat4")), "a mat4");
  EXPECT_EQ(describe(*parse_typed_setter("SetFloat")), "a float");
  EXPECT_EQ(describe(*parse_typed_setter("setBool")), "an int (or a bool)");
  EXPECT_EQ(describe(*parse_typed_setter("setUniform3f")), "a vec3");
  EXPECT_FALSE(parse_typed_setter("setUniform"));
  EXPECT_FALSE(parse_typed_setter("setUniformValue"));
}

}  // namespace
}  // namespace fiatlux::hostlint

namespace fiatlux::hostlint {
namespace {

// "key=shaders" per program build, in order.
std::string builds(const HostScan& s) {
  std::string out;
  for (const auto& b : s.programs) {
    out += (out.empty() ? "" : " ") + b.key + "@" + b.function + "=";
    for (size_t i = 0; i < b.shaders.size(); ++i) out += (i ? "," : "") + b.shaders[i];
  }
  return out;
}

TEST(ScannerPrograms, BuildsFromShaderFiles) {
  EXPECT_EQ(builds(scan("Shader lit(\"a.vert\", \"a.frag\");\n"
                        "void init() {\n"
                        "  sky = new Shader(\"sky.vs\", \"sky.fs\");\n"
                        "  fx = std::make_unique<Shader>(\"fx.vert\", \"fx.frag\");\n"
                        "  axes = LoadShaders(\"shaders/axes.vsh\", \"shaders/axes.fsh\");\n"
                        "  return Shader(\"no.vert\", \"no.frag\");\n"
                        "}\n"
                        "R::R() : pts(\"p.vert\", \"p.frag\") {}\n")),
            "lit@=a.vert,a.frag sky@init=sky.vs,sky.fs fx@init=fx.vert,fx.frag "
            "axes@init=shaders/axes.vsh,shaders/axes.fsh pts@R::R=p.vert,p.frag");
  // A function that reads its files for glShaderSource and keeps glCreateProgram()'s result.
  EXPECT_EQ(builds(scan("void R::initSky() {\n"
                        "  std::string vs = readFile(\"sky.vert\");\n"
                        "  m_sky = glCreateProgram();\n"
                        "}\n")),
            "vs@R::initSky=sky.vert m_sky@R::initSky=sky.vert");
  // Inline GLSL and a bare extension are no paths.
  EXPECT_EQ(builds(scan("auto s = Shader(\"#version 330\\nvoid main(){}\", \".frag\");")), "");
}

TEST(ScannerPrograms, ALookupsProgram) {
  const auto s = scan(
      "void draw(Shader& param) {\n"
      "  lit.setVec3(\"eye\", e);\n"
      "  glGetUniformLocation(m_sky->ID, \"sky\");\n"
      "  glUseProgram(axes);\n"
      "  glGetUniformLocation(ID, name);\n"
      "  setFloat(\"x\", 1.0f);\n"
      "  fx.use();\n"
      "  setFloat(\"y\", 1.0f);\n"
      "  param.setInt(\"z\", 1);\n"
      "}\n");
  std::string got;
  for (const auto& l : s.lookups)
    got += (got.empty() ? "" : " ") + display_name(l.name.pattern) + "=" + l.program +
           (l.program_param ? "(param)" : "");
  EXPECT_EQ(got, "eye=lit sky=m_sky->ID *=ID x=axes y=fx z=param(param)");
}

}  // namespace
}  // namespace fiatlux::hostlint

// The host rules on the fixtures in tests/hostlint/: each finding by rule id and line:col.
#include <gtest/gtest.h>

#include <optional>
#include <set>

#include "hostlint/hostlint.h"
#include "hostlint/internal/scanner.h"

namespace fiatlux::hostlint {
namespace {

const std::string kSource = FIATLUX_SOURCE_DIR;

struct Pair {
  std::string spec, vertex, fragment;
};
const Pair kReference{"specs/cse167.json", "shaders/reference/shader.vert",
                      "shaders/reference/shader.frag"};
const Pair kArrays{"tests/hostlint/specs/arrays.json", "tests/hostlint/shaders/arrays.vert",
                   "tests/hostlint/shaders/arrays.frag"};

SourceFile read(const std::string& rel) {
  auto f = load_text_file(kSource + "/" + rel, "test input");
  EXPECT_TRUE(f.ok()) << rel;
  return f.ok() ? *f : SourceFile{};
}

// Every host diagnostic of the pair and host files (paths under the source tree), sorted. Checks on
// the way that each carries its catalogue severity.
DiagnosticSink host_lint(const Pair& pair, const std::vector<std::string>& host,
                         const std::string& fragment_text = "",
                         const std::vector<Pair>& other_pairs = {},
                         const std::optional<std::set<std::string>>& driver_active = {}) {
  auto spec = spec::load_spec(kSource + "/" + pair.spec);
  EXPECT_TRUE(spec.ok()) << (spec.ok() ? "" : spec.error().format());
  SourceFile fs = read(pair.fragment);
  if (!fragment_text.empty()) fs.text = fragment_text;
  DiagnosticSink shader;
  const SourceFile vs = read(pair.vertex);
  const auto compiled = frontend::compile(vs, fs, shader);
  HostLintOptions options{vs.path, fs.path, {}, vs.text, fs.text, driver_active};
  for (const auto& o : other_pairs) {
    DiagnosticSink ignored;
    const SourceFile ovs = read(o.vertex), ofs = read(o.fragment);
    options.others.push_back({ovs.path, ofs.path, frontend::compile(ovs, ofs, ignored)});
  }
  std::vector<std::string> paths;
  for (const auto& h : host) paths.push_back(kSource + "/" + h);
  auto files = load_host_sources(paths);
  EXPECT_TRUE(files.ok()) << (files.ok() ? "" : files.error().format());
  DiagnosticSink out;
  if (!spec.ok() || !files.ok()) return out;
  run_host_lint(*spec, compiled, *files, out, options);
  out.sort();
  for (const auto& d : out.items()) {
    const auto* rule = find_rule(d.rule);
    EXPECT_TRUE(rule) << d.rule;
    // An undeclared name like nothing the shaders declare is a warning (another program's?).
    if (rule && !(d.rule == "host-name-undeclared" && d.severity == Severity::Warning)) {
      EXPECT_EQ(d.severity, rule->severity) << d.rule;
    }
  }
  return out;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "rule line:col" for the findings in files ending with `file`.
std::vector<std::string> in(const DiagnosticSink& s, const std::string& file) {
  std::vector<std::string> out;
  for (const auto& d : s.items())
    if (ends_with(d.where.file, file))
      out.push_back(d.rule + " " + std::to_string(d.where.line) + ":" +
                    std::to_string(d.where.column));
  return out;
}

// The finding at file:line:col (an empty one, and a test failure, when there is none).
Diagnostic at(const DiagnosticSink& s, const std::string& file, int line, int column) {
  for (const auto& d : s.items())
    if (ends_with(d.where.file, file) && d.where.line == line && d.where.column == column) return d;
  ADD_FAILURE() << "no finding at " << file << ":" << line << ":" << column;
  return {};
}

using V = std::vector<std::string>;

TEST(HostRules, SlidesBindIsCleanForItsNames) {
  auto s = host_lint(kReference, {"tests/hostlint/slides/DirectionalLight.cpp"});
  EXPECT_EQ(in(s, "DirectionalLight.cpp"), V{});
  // The rest of the interface is nobody's: the slides' file sets only these two.
  EXPECT_EQ(in(s, "shader.frag"), (V{"host-uniform-never-set 7:14", "host-uniform-never-set 14:3",
                                     "host-uniform-never-set 19:10", "host-uniform-never-set 20:10",
                                     "host-uniform-never-set 21:10", "host-uniform-never-set 31:3",
                                     "host-uniform-never-set 43:3"}));
  EXPECT_EQ(in(s, "shader.vert"), (V{"host-uniform-never-set 7:14", "host-uniform-never-set 8:14",
                                     "host-uniform-never-set 9:14"}));
  EXPECT_EQ(at(s, "shader.frag", 7, 14).message,
            "no host code sets 'eye' (the camera position): it reads as zero");
  EXPECT_EQ(at(s, "shader.frag", 31, 3).message,
            "no host code sets any member of 'pointLight' (the point light): its 6 uniforms read "
            "as zero");
}

TEST(HostRules, SlidesMisspeltMemberIsFoundWithTheSuggestion) {
  auto s = host_lint(kReference, {"tests/hostlint/slides_misspelt/DirectionalLight.cpp"});
  EXPECT_EQ(in(s, "DirectionalLight.cpp"),
            (V{"host-name-undeclared 8:5", "host-name-undeclared 11:5"}));
  EXPECT_EQ(at(s, "DirectionalLight.cpp", 8, 5).message,
            "the shaders declare no uniform 'dirlight.on': glGetUniformLocation returns -1 and the "
            "value is never set");
  EXPECT_EQ(at(s, "DirectionalLight.cpp", 8, 5).hint,
            "did you mean 'dirLight.on'? (GLSL names are case-sensitive)");
  EXPECT_EQ(at(s, "DirectionalLight.cpp", 11, 5).hint, "did you mean 'dirLight.dir'?");
}

TEST(HostRules, Undeclared) {
  auto s = host_lint(kReference, {"tests/hostlint/rules/undeclared.cpp"});
  EXPECT_EQ(in(s, "undeclared.cpp"),
            (V{"host-name-undeclared 9:49", "host-name-undeclared 11:21",
               "host-name-undeclared 12:20", "host-name-undeclared 13:46",
               "host-name-undeclared 14:38", "host-name-undeclared 17:48"}));
  EXPECT_EQ(s.errors(), 4);
  EXPECT_EQ(at(s, "undeclared.cpp", 13, 46).severity, Severity::Warning);
  EXPECT_EQ(at(s, "undeclared.cpp", 17, 48).severity, Severity::Warning);
  EXPECT_EQ(at(s, "undeclared.cpp", 17, 48).message,
            "the shaders declare no uniform 'lampColor', nor one like it: glGetUniformLocation "
            "returns -1 and the value is never set");
  EXPECT_EQ(at(s, "undeclared.cpp", 9, 49).hint,
            "look up each member by its full name: 'pointLight.on', 'pointLight.pos' or "
            "'pointLight.ambient'");
  EXPECT_EQ(at(s, "undeclared.cpp", 11, 21).message,
            "the shaders declare no uniform 'spotLight.cutOff': setFloat gets location -1 and sets "
            "nothing");
  EXPECT_EQ(at(s, "undeclared.cpp", 12, 20).hint, "did you mean 'pointLight.pos'?");
  EXPECT_EQ(at(s, "undeclared.cpp", 14, 38).hint, "did you mean 'normal'?");
}

TEST(HostRules, CommentsDisabledCodeRawStringsAndDefines) {
  auto s = host_lint(kReference, {"tests/hostlint/rules/lexical.cpp"});
  // Only the two real mistakes: everything in comments, #if 0 and a string is ignored, and the
  // #define'd, raw, adjacent and spliced names are all read as declared names.
  EXPECT_EQ(in(s, "lexical.cpp"), (V{"host-name-undeclared 27:47", "host-name-undeclared 28:48"}));
  EXPECT_EQ(at(s, "lexical.cpp", 27, 47).hint, "did you mean 'dirLight.on'?");
}

TEST(HostRules, NamesBuiltInLoops) {
  auto s = host_lint(kArrays, {"tests/hostlint/rules/loops.cpp"});
  EXPECT_EQ(in(s, "loops.cpp"), (V{"host-name-undeclared 20:25", "host-name-undeclared 23:21",
                                   "host-name-undeclared 27:47"}));
  EXPECT_EQ(at(s, "loops.cpp", 20, 25).hint, "did you mean 'pointLights[*].attenuation'?");
  EXPECT_EQ(at(s, "loops.cpp", 23, 21).message,
            "'pointLights[4].attenuation' is past the end of its array (the shaders declare "
            "'pointLights[0].attenuation' to 'pointLights[3].attenuation'): setFloat gets location "
            "-1 and sets nothing");
  // Each member of each element is set by a pattern, but for the misspelt attenuation: only
  // element 3 has it, by its own name.
  std::vector<std::string> never_set;
  for (const auto& d : s.items()) {
    if (d.rule == "host-uniform-never-set" && d.message.find("pointLights") != std::string::npos)
      never_set.push_back(d.message.substr(0, 46) + " " + std::to_string(d.where.line) + ":" +
                          std::to_string(d.where.column));
  }
  EXPECT_EQ(never_set, (V{"no host code sets 'pointLights[0].attenuation' 30:11",
                          "no host code sets 'pointLights[1].attenuation' 30:11",
                          "no host code sets 'pointLights[2].attenuation' 30:11"}));
}

TEST(HostRules, UniformCallTypes) {
  auto s = host_lint(kArrays, {"tests/hostlint/rules/types.cpp"});
  EXPECT_EQ(in(s, "types.cpp"),
            (V{"host-uniform-type 7:5", "host-uniform-type 8:5", "host-uniform-type 9:5",
               "host-uniform-type 11:5", "host-uniform-type 12:5", "host-uniform-type 14:5",
               "host-uniform-type 19:5", "host-uniform-type 20:12", "host-uniform-type 21:12",
               "host-uniform-type 22:5", "host-uniform-type 33:5"}));
  EXPECT_EQ(at(s, "types.cpp", 7, 5).message,
            "glUniform1f sets a float, but 'material.ambient' is a vec3: the call fails with "
            "GL_INVALID_OPERATION and the uniform keeps its old value");
  EXPECT_EQ(at(s, "types.cpp", 7, 5).hint, "use glUniform3fv (or glUniform3f)");
  EXPECT_EQ(at(s, "types.cpp", 9, 5).message,
            "glUniform3fv is given a count of 2, but 'material.specular' is one vec3, not an "
            "array: the call fails with GL_INVALID_OPERATION");
  EXPECT_EQ(at(s, "types.cpp", 14, 5).hint, "pass at most 2 (the array's size is 4)");
  EXPECT_EQ(at(s, "types.cpp", 33, 5).hint, "use glUniformMatrix4fv");  // a member, set in init
}

TEST(HostRules, LookupsEveryFrame) {
  auto s = host_lint(kReference, {"tests/hostlint/rules/per_frame.cpp"});
  EXPECT_EQ(in(s, "per_frame.cpp"),
            (V{"host-lookup-per-frame 12:54", "host-lookup-per-frame 22:52"}));
  EXPECT_EQ(at(s, "per_frame.cpp", 12, 54).message,
            "'Renderer::drawScene' runs every frame (by its name) and looks up 2 locations each "
            "time: 'view', 'projection'");
  EXPECT_EQ(at(s, "per_frame.cpp", 22, 52).message,
            "the loop at 21:5 runs every frame (it calls glDrawArrays) and looks up 2 locations "
            "each time: 'eye', 'dirLight.on'");
}

TEST(HostRules, NamesBuiltAtRunTime) {
  auto s = host_lint(kReference, {"tests/hostlint/rules/unresolved.cpp"});
  EXPECT_EQ(in(s, "unresolved.cpp"), (V{"host-name-unresolved 16:48", "host-name-unresolved 17:47",
                                        "host-name-unresolved 18:47"}));
  EXPECT_EQ(at(s, "unresolved.cpp", 16, 48).message,
            "fiatlux cannot check the name glGetUniformLocation is given: it is built at run time "
            "from parameter 'prefix' ('*.pos')");
  // '*.pos' may be pointLight.pos or spotLight.pos: no never-set for those, and every never-set
  // says that some names could not be read.
  for (const auto& d : s.items()) {
    if (d.rule != "host-uniform-never-set") continue;
    EXPECT_EQ(d.message.find(".pos'"), std::string::npos) << d.message;
    EXPECT_NE(d.hint.find("3 names in the host code could not be read"), std::string::npos);
  }
  EXPECT_EQ(at(s, "shader.frag", 25, 10).rule, "host-uniform-never-set");  // pointLight.on
}

TEST(HostRules, InactiveUniform) {
  auto s = host_lint(kArrays, {"tests/hostlint/rules/inactive.cpp"});
  EXPECT_EQ(in(s, "inactive.cpp"), V{"host-name-inactive 4:48"});
}

// A member glslang counts as used but the driver drops: the driver's list of active uniforms
// (here as a driver might give it, without spotLight.exponent) says so.
TEST(HostRules, InactiveByTheDriver) {
  DiagnosticSink shader;
  const auto compiled =
      frontend::compile(read(kReference.vertex), read(kReference.fragment), shader);
  std::set<std::string> active;
  for (const auto& u : compiled.reflection.uniforms)
    if (u.name != "spotLight.exponent") active.insert(u.name);
  auto s = host_lint(kReference, {"tests/hostlint/complete"}, "", {}, active);
  EXPECT_EQ(in(s, "Scene.cpp"), (V{"host-name-unresolved 36:24", "host-name-inactive 41:21"}));
  EXPECT_EQ(at(s, "Scene.cpp", 41, 21).message,
            "'spotLight.exponent' is used in the shaders, but the GL driver optimises it out of "
            "the linked program: setFloat gets location -1 and sets nothing");
  // No driver asked: glslang's word stands.
  EXPECT_EQ(in(host_lint(kReference, {"tests/hostlint/complete"}), "Scene.cpp"),
            V{"host-name-unresolved 36:24"});
}

TEST(HostRules, WrappersNamedInTheSpec) {
  auto s = host_lint(kArrays, {"tests/hostlint/rules/custom_setter.cpp"});
  EXPECT_EQ(in(s, "custom_setter.cpp"), V{"host-name-undeclared 5:19"});
  EXPECT_EQ(at(s, "custom_setter.cpp", 5, 19).hint, "did you mean 'spotLight.dir'?");
  // The default list does not know uploadVec3.
  EXPECT_EQ(
      in(host_lint(kReference, {"tests/hostlint/rules/custom_setter.cpp"}), "custom_setter.cpp"),
      V{});
}

TEST(HostRules, CompleteHostSetsEverything) {
  auto s = host_lint(kReference, {"tests/hostlint/complete"});
  EXPECT_EQ(in(s, ""), V{"host-name-unresolved 36:24"});
  EXPECT_EQ(at(s, "tests/hostlint/complete/Scene.cpp", 36, 24).rule, "host-name-unresolved");
  EXPECT_EQ(s.errors() + s.warnings(), 0);
}

TEST(HostRules, AHostThatFollowsTheSpecAgainstAShaderThatDoesNot) {
  // The slides' cutOff: the shader misspells the spec's member, the host uses the spec's name.
  std::string frag = read(kReference.fragment).text;
  for (size_t at = frag.find("cutoff"); at != std::string::npos; at = frag.find("cutoff", at))
    frag.replace(at, 6, "cutOff");
  auto s = host_lint(kReference, {"tests/hostlint/complete"}, frag);
  EXPECT_EQ(in(s, "Scene.cpp"), (V{"host-name-unresolved 36:24", "host-name-undeclared 40:21"}));
  EXPECT_EQ(at(s, "Scene.cpp", 40, 21).hint,
            "did you mean 'spotLight.cutOff'? (GLSL names are case-sensitive); 'spotLight.cutoff' "
            "is the spec's name for the spot light's cutoff: the shaders must declare it (see the "
            "shader diagnostics)");
}

TEST(HostRules, ShadersThatDoNotCompileAreCheckedByTheirDeclarations) {
  // A compile error at the end: the names are read from the declarations, so the misspelt host
  // names show with the compile error.
  const std::string broken = read(kReference.fragment).text + "\nvoid broken() { nope }\n";
  auto s = host_lint(kReference, {"tests/hostlint/slides_misspelt/DirectionalLight.cpp"}, broken);
  EXPECT_EQ(in(s, "DirectionalLight.cpp"),
            (V{"host-name-undeclared 8:5", "host-name-undeclared 11:5"}));
  EXPECT_EQ(at(s, "DirectionalLight.cpp", 11, 5).hint, "did you mean 'dirLight.dir'?");
  // Struct members, arrays of structs and basic arrays all read; no type is judged.
  auto arrays =
      host_lint(kArrays, {"tests/hostlint/rules/loops.cpp"}, read(kArrays.fragment).text + "\n}\n");
  EXPECT_EQ(in(arrays, "loops.cpp"), (V{"host-name-undeclared 20:25", "host-name-undeclared 23:21",
                                        "host-name-undeclared 27:47"}));
  auto types =
      host_lint(kArrays, {"tests/hostlint/rules/types.cpp"}, read(kArrays.fragment).text + "\n}\n");
  EXPECT_EQ(in(types, "types.cpp"), V{});
  // Nothing readable: nothing is judged against it.
  auto none = host_lint(kReference, {"tests/hostlint/slides_misspelt/DirectionalLight.cpp"},
                        "#version 330 core\nvoid main() { nope }\n");
  EXPECT_EQ(in(none, "DirectionalLight.cpp"), V{});
}

TEST(HostRules, CatalogueIdsAreUniqueAndApartFromTheShaderLints) {
  std::set<std::string> ids;
  for (const auto& r : lint::rule_catalog()) ids.insert(r.id);
  for (const auto& r : rule_catalog()) {
    EXPECT_TRUE(ids.insert(r.id).second) << r.id;
    EXPECT_EQ(std::string(r.id).rfind("host-", 0), 0u) << r.id;
    EXPECT_GT(std::string(r.description).size(), 20u);
  }
  EXPECT_EQ(rule_catalog().size(), 7u);
}

// Doubling #defines past the expansion budget: the scan ends, and says where it stopped expanding.
TEST(HostRules, AMacroBombIsScannedWithinTheBudgetAndSaysWhere) {
  std::string text = "#define H0 \"x\"\n";
  for (int i = 1; i <= 30; ++i)
    text += "#define H" + std::to_string(i) + " H" + std::to_string(i - 1) + " H" +
            std::to_string(i - 1) + "\n";
  text += "void draw(unsigned p) {\n  glGetUniformLocation(p, H30);\n}\n";
  const auto scan = scan_host(SourceFile{"bomb.cpp", text}, ScanOptions{});
  ASSERT_TRUE(scan.over_budget.has_value());
  EXPECT_EQ(scan.over_budget->file, "bomb.cpp");
  EXPECT_EQ(scan.over_budget->line, 33);
  EXPECT_FALSE(scan.over_budget_macro.empty());
  const auto small = scan_host(
      SourceFile{"small.cpp",
                 "#define N \"dirLight.on\"\nvoid f(unsigned p) { glGetUniformLocation(p, N); }\n"},
      ScanOptions{});
  EXPECT_FALSE(small.over_budget.has_value());
}

}  // namespace
}  // namespace fiatlux::hostlint

namespace fiatlux::hostlint {
namespace {

const Pair kParticles{"specs/cse167.json", "tests/hostlint/shaders/particle.vert",
                      "tests/hostlint/shaders/particle.frag"};

// The messages of the findings that judge a name or a type (not the notes that list names).
std::vector<std::string> judged_messages(const DiagnosticSink& s) {
  std::vector<std::string> out;
  for (const auto& d : s.items())
    if (d.rule == "host-name-undeclared" || d.rule == "host-uniform-type" ||
        d.rule == "host-name-inactive")
      out.push_back(d.message);
  return out;
}

bool mentions(const std::vector<std::string>& messages, const std::string& name) {
  for (const auto& m : messages)
    if (m.find("'" + name + "'") != std::string::npos) return true;
  return false;
}

// A C++ project: a shader class whose setters are found by their bodies, a renderer with four
// programs (lit, particles, skybox, axes), each lookup judged against its own program's pair.
TEST(HostProjects, CppRendererWithFourPrograms) {
  const std::string dir = "tests/hostlint/projects/renderer";
  auto s = host_lint(kReference, {dir});
  EXPECT_EQ(in(s, "Renderer.cpp"), (V{"host-name-unresolved 17:27", "host-name-undeclared 50:18",
                                      "host-name-undeclared 55:18", "host-uniform-type 69:5",
                                      "host-lookup-per-frame 69:56", "host-uniform-type 70:12",
                                      "host-name-undeclared 71:27", "host-lookup-per-frame 93:51",
                                      "host-name-undeclared 98:48", "host-name-undeclared 99:47"}));
  EXPECT_EQ(in(s, "ShaderProgram.cpp"), V{});  // the wrappers' own bodies pass the name on
  EXPECT_EQ(in(s, "ShaderProgram.h"), V{});
  // A member written atten in C++ and attenuation in GLSL, through a found wrapper.
  EXPECT_EQ(at(s, "Renderer.cpp", 50, 18).message,
            "the shaders declare no uniform 'pointLight.atten': SetUniform gets location -1 and "
            "sets nothing");
  EXPECT_EQ(at(s, "Renderer.cpp", 50, 18).hint, "did you mean 'pointLight.attenuation'?");
  // The overload SetUniform(const std::string&, float), told by its argument 2.0f.
  EXPECT_EQ(at(s, "Renderer.cpp", 70, 12).message,
            "SetUniform sets a float, but 'pointLight.pos' is a vec3: the call fails with "
            "GL_INVALID_OPERATION and the uniform keeps its old value");
  EXPECT_EQ(at(s, "Renderer.cpp", 69, 5).message,
            "glUniformMatrix4fv sets a mat4, but 'eye' is a vec3: the call fails with "
            "GL_INVALID_OPERATION and the uniform keeps its old value");
  // The lit program's own lookup of a name it lacks is an error, like the pair's names or not.
  EXPECT_EQ(at(s, "Renderer.cpp", 71, 27).severity, Severity::Error);
  // tint(GLuint program, ...): a program only known as a parameter, judged by its names: like
  // nothing here, a warning; like the material's members, an error.
  EXPECT_EQ(at(s, "Renderer.cpp", 98, 48).severity, Severity::Warning);
  EXPECT_EQ(at(s, "Renderer.cpp", 99, 47).severity, Severity::Error);
  // The particles', skybox's and axes' uniforms are not judged against the lit pair.
  const auto judged = judged_messages(s);
  for (const char* other : {"color", "pointSize", "skyView", "axisColor", "spotLight.exponent"})
    EXPECT_FALSE(mentions(judged, other)) << other;
  // Never set: material.* is set through a table of names; spotLight.exponent only by the
  // particles' program, which is not the lit one's.
  EXPECT_EQ(in(s, "shader.frag"), (V{"host-uniform-never-set 30:11", "host-uniform-never-set 37:11",
                                     "host-uniform-never-set 38:11"}));
  EXPECT_EQ(at(s, "shader.frag", 38, 11).message,
            "no host code sets 'spotLight.exponent' (the spot light's exponent): it reads as zero");
  EXPECT_EQ(in(s, "shader.vert"), V{});

  // With the particles' pair named, a name it declares is no finding where the program is
  // unknown (tint's "eyeTint" and "material.tint"), error or not.
  auto with = host_lint(kReference, {dir}, "", {kParticles});
  auto expected = in(s, "Renderer.cpp");
  expected.resize(expected.size() - 2);
  EXPECT_EQ(in(with, "Renderer.cpp"), expected);
}

TEST(HostProjects, WrappersAreFoundByTheirBodies) {
  std::vector<SourceFile> files;
  for (const char* f : {"include/ShaderProgram.h", "src/ShaderProgram.cpp", "src/Renderer.cpp"})
    files.push_back(read(std::string("tests/hostlint/projects/renderer/") + f));
  std::set<std::string> found;
  for (const auto& scan : scan_project(files, ScanOptions{}))
    for (const auto& w : scan.wrappers)
      found.insert(w.name + "(" + std::to_string(w.name_param) + ", " + w.value_type + ") " +
                   (w.setter ? describe(*w.setter) : "no type"));
  EXPECT_EQ(found, (std::set<std::string>{
                       "SetUniform(0, float) a float", "SetUniform(0, mat4) a mat4",
                       "SetUniform(0, vec3) a vec3", "SetUniformInt(0, int) an int (or a bool)",
                       "location(0, ) no type", "setFlag(0, bool) an int (or a bool)",
                       "setUniform4Vec(0, vec4) a vec4"}));
  // A free function taking the program first: the name is its second parameter.
  const auto scans =
      scan_project({SourceFile{"u.cpp",
                               "void setVec(GLuint p, const char* n, const float* v) {\n"
                               "  glUniform3fv(glGetUniformLocation(p, n), 1, v);\n}\n"
                               "void draw(GLuint lit) { setVec(lit, \"eye\", e); }\n"}},
                   ScanOptions{});
  ASSERT_EQ(scans.front().wrappers.size(), 1u);
  EXPECT_EQ(scans.front().wrappers.front().program_param, 0);
  EXPECT_EQ(scans.front().wrappers.front().name_param, 1);
  ASSERT_EQ(scans.front().lookups.size(), 2u);
  EXPECT_EQ(scans.front().lookups[1].name.pattern, "eye");
  EXPECT_EQ(scans.front().lookups[1].program, "lit");
}

TEST(HostProjects, RustHost) {
  auto s = host_lint(kReference, {"tests/hostlint/projects/rust"});
  EXPECT_EQ(in(s, "scene.rs"), (V{"host-lookup-per-frame 21:61", "host-name-undeclared 25:60",
                                  "host-uniform-type 27:17", "host-name-unresolved 30:64",
                                  "host-name-undeclared 41:71", "host-name-undeclared 41:88"}));
  EXPECT_EQ(at(s, "scene.rs", 25, 60).hint, "did you mean 'dirLight.dir'?");  // CString::new
  EXPECT_EQ(at(s, "scene.rs", 27, 17).hint, "use glUniform1f");
  EXPECT_EQ(at(s, "scene.rs", 41, 71).message,
            "'pointLight' is a struct, which has no location: glium finds no uniform of that name "
            "and the value goes nowhere");
  EXPECT_FALSE(mentions(judged_messages(s), "skybox"));  // the skybox's program
}

TEST(HostProjects, JavaScriptAndTypeScriptHost) {
  auto s = host_lint(kReference, {"tests/hostlint/projects/webgl"});
  EXPECT_EQ(in(s, "main.js"), (V{"host-name-undeclared 10:40", "host-name-unresolved 14:45",
                                 "host-lookup-per-frame 22:48", "host-uniform-type 23:6",
                                 "host-name-undeclared 24:47"}));
  EXPECT_EQ(at(s, "main.js", 14, 45).message,
            "fiatlux cannot check the name glGetUniformLocation is given: it is built at run time "
            "from 'member' ('pointLight.*')");
  EXPECT_EQ(in(s, "materials.ts"), (V{"host-name-undeclared 9:7", "host-name-undeclared 16:21"}));
  EXPECT_EQ(at(s, "materials.ts", 9, 7).hint, "did you mean 'dirLight.dir'?");
  EXPECT_EQ(at(s, "materials.ts", 16, 21).hint,
            "did you mean 'eye'? (GLSL names are case-sensitive)");
  EXPECT_FALSE(mentions(judged_messages(s), "color"));  // the particles' program
}

TEST(HostProjects, PythonHost) {
  auto s = host_lint(kReference, {"tests/hostlint/projects/python"});
  EXPECT_EQ(in(s, "renderer.py"), (V{"host-name-undeclared 13:52", "host-name-unresolved 16:56",
                                     "host-uniform-type 17:9", "host-lookup-per-frame 21:53"}));
  EXPECT_EQ(at(s, "renderer.py", 13, 52).hint, "did you mean 'spotLight.cutoff'?");
  EXPECT_EQ(at(s, "renderer.py", 21, 53).message,
            "'Renderer::draw_axes' runs every frame (by its name) and looks up 2 locations each "
            "time: 'axisColor', 'axisWidth'");
  // moderngl's prog["..."]; a dict's ["..."] is not a lookup.
  EXPECT_EQ(in(s, "viewer.py"), V{"host-name-undeclared 8:10"});
  EXPECT_EQ(at(s, "viewer.py", 8, 10).message,
            "the shaders declare no uniform 'pointLight.atten': moderngl raises a KeyError for it");
}

}  // namespace
}  // namespace fiatlux::hostlint

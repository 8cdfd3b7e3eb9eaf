#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <memory>
#include <mutex>
#include <regex>

#include "frontend/frontend.h"
#include "frontend/info_log.h"
#include "frontend/reflect.h"

namespace fiatlux::frontend {
namespace {

void init_glslang_once() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

std::unique_ptr<glslang::TShader> compile_stage(const SourceFile& file, EShLanguage lang,
                                                bool& ok, DiagnosticSink& sink) {
  auto shader = std::make_unique<glslang::TShader>(lang);
  const char* text = file.text.c_str();
  const int length = static_cast<int>(file.text.size());
  const char* name = file.path.c_str();
  shader->setStringsWithLengthsAndNames(&text, &length, &name, 1);
  // Plain desktop GLSL as a GL driver sees it: no client API, no SPIR-V target. (With
  // EShClientOpenGL glslang demands Vulkan-style layouts on every uniform.)
  shader->setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientNone, 0);
  shader->setEnvClient(glslang::EShClientNone, glslang::EShTargetClientVersion(0));
  shader->setEnvTarget(glslang::EShTargetNone, glslang::EShTargetLanguageVersion(0));
  ok = shader->parse(GetDefaultResources(), 110, false, EShMsgDefault);
  remap_info_log(shader->getInfoLog(), file, "compile", sink);
  return shader;
}

}  // namespace

const char* stage_name(Stage s) { return s == Stage::Vertex ? "vertex" : "fragment"; }

std::string TypeInfo::str() const {
  if (array_size > 0) return name + "[" + std::to_string(array_size) + "]";
  if (array_size < 0) return name + "[]";
  return name;
}

const DeclaredUniform* Reflection::uniform(const std::string& n) const {
  for (const auto& u : uniforms)
    if (u.name == n) return &u;
  return nullptr;
}

const InterfaceVar* Reflection::attribute(const std::string& n) const {
  for (const auto& a : attributes)
    if (a.name == n) return &a;
  return nullptr;
}

VersionLine find_version(const SourceFile& file) {
  static const std::regex re(R"(^[ \t]*#[ \t]*version[ \t]+(\d+)(?:[ \t]+(\w+))?)");
  VersionLine v;
  int line = 0;
  size_t start = 0;
  while (start < file.text.size()) {
    ++line;
    size_t end = file.text.find('\n', start);
    std::string l = file.text.substr(start, end == std::string::npos ? std::string::npos
                                                                     : end - start);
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

CompileResult compile(const SourceFile& vertex, const SourceFile& fragment, DiagnosticSink& sink) {
  init_glslang_once();
  CompileResult result;
  auto vs = compile_stage(vertex, EShLangVertex, result.vertex_ok, sink);
  auto fs = compile_stage(fragment, EShLangFragment, result.fragment_ok, sink);

  auto version = find_version(vertex);
  result.reflection.version = version.number > 0 ? version.number : 110;
  result.reflection.version_given = version.number != 0;
  result.reflection.profile = version.profile;
  result.reflection.version_where = version.where;

  if (result.vertex_ok && vs->getIntermediate())
    reflect_stage(*vs->getIntermediate(), Stage::Vertex, vertex, result.reflection);
  if (result.fragment_ok && fs->getIntermediate())
    reflect_stage(*fs->getIntermediate(), Stage::Fragment, fragment, result.reflection);
  if (!result.vertex_ok || !result.fragment_ok) return result;

  glslang::TProgram program;
  program.addShader(vs.get());
  program.addShader(fs.get());
  result.linked = program.link(EShMsgDefault);
  // Link messages name no line; file them under the fragment shader, the consumer of the
  // interface, unless the message names the vertex stage.
  std::string log = program.getInfoLog();
  const bool vertex_msg = log.find("vertex") != std::string::npos &&
                          log.find("fragment") == std::string::npos;
  remap_info_log(log, vertex_msg ? vertex : fragment, "link", sink);
  if (!result.linked) return result;
  // Reflect every uniform of every stage as used only by the stages that really use it.
  if (program.buildReflection(EShReflectionAllBlockVariables | EShReflectionBasicArraySuffix))
    mark_live_uniforms(program, result.reflection);
  return result;
}

}  // namespace fiatlux::frontend

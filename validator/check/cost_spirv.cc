// SPIR-V instruction counts per stage, from glslang's own SPIR-V generator (glslang::SPIRV, which
// Debian's glslang-dev ships as libSPIRV.a with SPIRV-Tools). The pair is parsed again exactly as
// the front end parses it (plain desktop GLSL, no client, no SPIR-V target), so glslang reuses the
// built-in symbol tables lint already made: about 1 ms. Parsing for OpenGL SPIR-V instead
// (EShClientOpenGL, as `glslangValidator -G --aml`) gives the same counts on the reference pair
// but builds another set of tables, 25 ms. GlslangToSpv translates either tree; unoptimised.
// Only instructions inside function bodies are counted (the shader's work, not its declarations).
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <memory>
#include <mutex>
#include <vector>

#include "check/internal/cost.h"
#include "common/glsl_version.h"

namespace fiatlux::check {
namespace {

int body_instructions(const std::vector<unsigned>& words) {
  constexpr unsigned kOpFunction = 54, kOpFunctionEnd = 56;
  int count = 0;
  bool inside = false;
  for (size_t i = 5; i < words.size();) {  // 5 header words
    const unsigned op = words[i] & 0xffffu, length = words[i] >> 16;
    if (length == 0) return -1;  // malformed
    if (op == kOpFunction) inside = true;
    else if (op == kOpFunctionEnd) inside = false;
    else if (inside) ++count;
    i += length;
  }
  return count;
}

}  // namespace

void count_spirv(const SourceFile& vertex, const SourceFile& fragment, ShaderCost& cost) {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
  // SPIR-V has no fixed-function state: glslang's generator crashes on legacy built-ins such as
  // ftransform() (measured: SIGSEGV in spv::Builder::accessChainLoad), so legacy GLSL gets no count.
  for (const SourceFile* f : {&vertex, &fragment}) {
    if (find_version(*f).glsl_profile() == GlslProfile::Compatibility) {
      cost.spirv_error = "SPIR-V has no form of legacy GLSL's fixed-function built-ins";
      return;
    }
  }
  const EShMessages messages = static_cast<EShMessages>(EShMsgDefault);
  std::unique_ptr<glslang::TShader> shaders[2];
  const SourceFile* files[2] = {&vertex, &fragment};
  const EShLanguage stages[2] = {EShLangVertex, EShLangFragment};
  glslang::TProgram program;
  for (int k = 0; k < 2; ++k) {
    shaders[k] = std::make_unique<glslang::TShader>(stages[k]);
    const char* text = files[k]->text.c_str();
    const int length = static_cast<int>(files[k]->text.size());
    shaders[k]->setStringsWithLengths(&text, &length, 1);
    const std::string preamble = define_lines(*files[k]);  // the host's defines, as compile() has
    if (!preamble.empty()) shaders[k]->setPreamble(preamble.c_str());
    shaders[k]->setEnvInput(glslang::EShSourceGlsl, stages[k], glslang::EShClientNone, 0);
    shaders[k]->setEnvClient(glslang::EShClientNone, glslang::EShTargetClientVersion(0));
    shaders[k]->setEnvTarget(glslang::EShTargetNone, glslang::EShTargetLanguageVersion(0));
    shaders[k]->setAutoMapLocations(true);
    shaders[k]->setAutoMapBindings(true);
    if (!shaders[k]->parse(GetDefaultResources(), 110, false, messages)) {
      cost.spirv_error = "glslang cannot make SPIR-V of this shader";
      return;
    }
    program.addShader(shaders[k].get());
  }
  if (!program.link(messages) || !program.mapIO()) {
    cost.spirv_error = "glslang cannot make SPIR-V of this pair";
    return;
  }
  int* out[2] = {&cost.vertex_spirv, &cost.fragment_spirv};
  for (int k = 0; k < 2; ++k) {
    std::vector<unsigned> words;
    spv::SpvBuildLogger logger;
    glslang::SpvOptions options;
    options.disableOptimizer = true;
    glslang::GlslangToSpv(*program.getIntermediate(stages[k]), words, &logger, &options);
    *out[k] = body_instructions(words);
  }
}

}  // namespace fiatlux::check

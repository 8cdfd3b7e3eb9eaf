// Walks glslang's intermediate trees (the EOpLinkerObjects node of each stage: every global the
// stage declares, used or not) and fills a Reflection.
#pragma once

#include "frontend/frontend.h"

namespace glslang {
class TIntermediate;
class TProgram;
}  // namespace glslang

namespace fiatlux::frontend {

void reflect_stage(const glslang::TIntermediate& intermediate, Stage stage, const SourceFile& file,
                   Reflection& out);

// Marks declared uniforms live from glslang's reflection of the linked program.
void mark_live_uniforms(glslang::TProgram& program, Reflection& out);

}  // namespace fiatlux::frontend

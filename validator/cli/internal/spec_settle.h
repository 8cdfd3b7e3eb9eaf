// `spec init`'s evidence: when the solution fails under its draft, the guesses a text cannot
// decide are settled by checking the solution (at quick quality) under their other values: the
// uniforms outside the model lint reports unknown (a mode, a toggle: the values the shaders
// compare them with), the selector values of the kinds sharing one struct, and the conventions a
// text can hide (ambient attenuated or cut by the cone, the directional light's sign, the cone's
// units, 1/(c d) or 1/(c d^2)). Each change is added to result.guesses, marked "(checked)".
#pragma once

#include "check/check.h"
#include "common/source.h"
#include "draft/draft.h"
#include "frontend/frontend.h"
#include "gl/backend.h"

namespace fiatlux::cli {

void settle_draft(gl::BackendKind kind, const frontend::Reflection& reflection,
                  const SourceFile& vs, const SourceFile& fs, draft::DraftResult& result);

}  // namespace fiatlux::cli

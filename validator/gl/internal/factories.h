// Internal to the GL seam: the factories RenderBackend::create dispatches to. Each returns an
// Error of kind Unavailable that names the library and the step that failed.
#pragma once

#include <memory>

#include "gl/backend.h"

namespace fiatlux::gl {

// "OpenGL 3.3 core", "OpenGL ES 3", ...: the context an error says could not be made.
const char* context_api_words(ContextApi api);

Expected<std::unique_ptr<RenderBackend>> create_egl_surfaceless(ContextApi api);
Expected<std::unique_ptr<RenderBackend>> create_egl_device(ContextApi api);
Expected<std::unique_ptr<RenderBackend>> create_osmesa(ContextApi api);

}  // namespace fiatlux::gl

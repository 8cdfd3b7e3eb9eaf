// Internal to the GL seam: the factories RenderBackend::create dispatches to. Each returns an
// Error of kind Unavailable that names the library and the step that failed.
#pragma once

#include <memory>

#include "gl/backend.h"

namespace fiatlux::gl {

Expected<std::unique_ptr<RenderBackend>> create_egl_surfaceless();
Expected<std::unique_ptr<RenderBackend>> create_egl_device();
Expected<std::unique_ptr<RenderBackend>> create_osmesa();

}  // namespace fiatlux::gl

# The GL seam: headless GL contexts (EGL surfaceless, EGL device, OSMesa) and a stub, behind
# gl/backend.h.
#
# GL entry points come from a glad 2 loader generated at build time in "mx" mode: every backend
# owns a GladGLContext filled through its own GetProcAddress (eglGetProcAddress or
# OSMesaGetProcAddress). Both libraries export GL symbols, so calling GL through per-backend
# function tables is what keeps an EGL backend from silently using libOSMesa's functions.
# libepoxy is not an option: under OSMesa it gets a NULL glGetString and aborts.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_program(FIATLUX_GLAD_EXECUTABLE glad REQUIRED)

# --reproducible: use the Khronos XML bundled with glad instead of fetching it from the network.
# --extensions= (empty): no extensions; the compatibility profile's 4.5 entry points, core's and
# the fixed-function matrix and array state that legacy GLSL reads. glad loads what the context's
# version offers, so a 3.3 core context or an OpenGL ES 3 context still loads.
set(glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${glad_dir}/src/gl.c ${glad_dir}/include/glad/gl.h ${glad_dir}/include/KHR/khrplatform.h
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${glad_dir}
  COMMAND ${FIATLUX_GLAD_EXECUTABLE} --reproducible --quiet --out-path ${glad_dir}
          --api gl:compatibility=4.5 --extensions= c --mx
  COMMENT "Generating the GL loader with glad"
  VERBATIM)
add_library(fiatlux_glad STATIC ${glad_dir}/src/gl.c)
# SYSTEM: the generated header is not ours to keep warning-clean.
target_include_directories(fiatlux_glad SYSTEM PUBLIC ${glad_dir}/include)

fiatlux_library(gl
  SOURCES backend.cc environment.cc egl_backend.cc gl_backend.cc gl_fixed_function.cc gl_draw.cc gl_batch.cc gl_blocks.cc gl_program.cc gl_textures.cc gl_timing.cc
          osmesa_backend.cc draw_clock.cc
          stub_backend.cc
  DEPS fiatlux_common
  # libOSMesa is not linked but opened on first use (osmesa_backend.cc): it brings libLLVM, which
  # costs every process ~17 ms at start. Its header is still needed.
  PRIVATE_DEPS fiatlux_glad OpenGL::EGL ${CMAKE_DL_LIBS})
target_include_directories(fiatlux_gl SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})

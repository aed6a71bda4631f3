// VTK rendering with no display and no X server: an OSMesa context made current by hand and a
// vtkGenericOpenGLRenderWindow drawing into it (Debian's VTK is built for X only, without
// VTK_OPENGL_HAS_OSMESA). The executable that links this must also link osmesa_glx_shim.cpp.
#pragma once

#include <string>

class vtkRenderer;

namespace compensim::report {

/// Renders `renderer` at width × height pixels into a PNG at `path` (through write_file, so
/// atomically). Throws std::runtime_error with the reason on failure.
void render_png_headless(vtkRenderer* renderer, int width, int height, const std::string& path);

}  // namespace compensim::report

// Which OpenGL the 3-D view gets. Multisampling (4× by default in VTK) is almost free on a GPU
// but multiplies the cost of each frame on a CPU rasteriser such as llvmpipe, so the view turns
// it off there.
#pragma once

#include <QString>

namespace compensim::widgets {

/// GL_RENDERER of a context in Qt's default surface format on this machine, e.g.
/// "llvmpipe (LLVM 15.0.6, 256 bits)"; empty when no OpenGL context can be made.
QString defaultOpenGLRenderer();

/// Whether `renderer` (a GL_RENDERER string) names a CPU rasteriser: Mesa's llvmpipe, softpipe
/// or swrast, or Windows' "GDI Generic" and "Microsoft Basic Render Driver".
bool isSoftwareRenderer(const QString& renderer);

}  // namespace compensim::widgets

#include "view3d/opengl_renderer.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QStringList>

namespace compensim::widgets {

QString defaultOpenGLRenderer() {
  QOffscreenSurface surface;
  surface.create();
  QOpenGLContext context;
  if (!surface.isValid() || !context.create() || !context.makeCurrent(&surface)) return {};
  const auto* name = reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER));
  QString renderer = name ? QString::fromLatin1(name) : QString();
  context.doneCurrent();
  return renderer;
}

bool isSoftwareRenderer(const QString& renderer) {
  static const QStringList kSoftware = {QStringLiteral("llvmpipe"),    QStringLiteral("softpipe"),
                                        QStringLiteral("swrast"),      QStringLiteral("Software Rasterizer"),
                                        QStringLiteral("GDI Generic"), QStringLiteral("Basic Render Driver")};
  for (const QString& s : kSoftware)
    if (renderer.contains(s, Qt::CaseInsensitive)) return true;
  return false;
}

}  // namespace compensim::widgets

// VTK 9.1 loads OpenGL through GLEW, which asks glXGetProcAddressARB for every entry point.
// With no X server there is no GLX; answering from OSMesa lets GLEW find the functions of the
// current OSMesa context. Linked into the headless report executable only — never the GUI.
#include <GL/osmesa.h>

extern "C" {
void* glXGetProcAddressARB(const unsigned char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
}
void* glXGetProcAddress(const unsigned char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
}
}

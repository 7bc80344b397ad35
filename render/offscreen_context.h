// OffscreenContext: an OpenGL 3.2 core-profile context that renders into memory through OSMesa,
// created by the program itself, with a vtkGenericOpenGLRenderWindow drawing into it. Every image
// upanel makes (scenes, charts) comes from one of these: no X server, no DISPLAY, no xvfb.
//
// Why it is built this way (Debian 12's VTK 9.1):
// - VTK is built for X only: a plain vtkRenderWindow, onscreen or offscreen, opens an X display
//   and aborts without one; there is no vtkOSOpenGLRenderWindow or EGL window.
// - vtkGenericOpenGLRenderWindow draws into whatever context its owner makes current, so the
//   owner (this class) creates an OSMesa context and answers the window's MakeCurrent /
//   IsCurrent / SupportsOpenGL / IsDirect events.
// - GLEW looks every GL entry point up through glXGetProcAddressARB, which without a GLX context
//   returns nothing usable. offscreen_context.cc therefore defines glXGetProcAddressARB and
//   glXGetProcAddress itself: while an OSMesa context is current they answer from
//   OSMesaGetProcAddress, otherwise they forward to libGL's. The executable exports these two
//   symbols (the link option comes with upanel::render), so GLEW, in its shared library, finds
//   them before libGL's. A program that links upanel::render thus renders VTK through OSMesa.
// - glewInit then fails on its GLX part (no GLX display), after loading every GL function; VTK
//   9.1 gives up on any glewInit failure. The program also answers glewInit: with an OSMesa
//   context current, the GLX-only failures count as success.
// - libOSMesa comes first among the executable's libraries, so that the GL 1.x functions VTK
//   calls directly (glGetString, glViewport...) are OSMesa's and not libGL's no-op dispatch.
// - The context is made current before every Render() and every read-back (Render, ReadPixels do
//   it), since other contexts (another OffscreenContext) may have been made current in between.
//
// Ownership: the context owns the colour buffer, the OSMesa context and the render window; the
// caller adds renderers to window(). Not thread-safe: use one thread per process for rendering.
#pragma once

#include <memory>
#include <string>

#include "render/image.h"

class vtkRenderWindow;

namespace upanel::render {

class OffscreenContext {
 public:
  // A context of width x height pixels with depth and stencil buffers; nullptr with a message
  // when OSMesa cannot make one (or the size is not positive, or beyond OSMesa's maximum).
  static std::unique_ptr<OffscreenContext> Create(int width, int height, std::string* error);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes the OSMesa context current on the calling thread. False when OSMesa refuses.
  bool MakeCurrent();
  // New pixel size; keeps the renderers. False with a message when it cannot.
  bool Resize(int width, int height, std::string* error);
  int width() const;
  int height() const;

  // The VTK window drawing into this context; add renderers to it. Owned by the context.
  vtkRenderWindow* window();
  // MakeCurrent, then window()->Render().
  void Render();
  // MakeCurrent, then reads the last rendered frame back (row 0 at the top).
  bool ReadPixels(RgbImage* image, std::string* error);
  // The GL_RENDERER and GL_VERSION strings of the context (e.g. "llvmpipe ..., 4.5 Mesa 22.3").
  std::string Description();

 private:
  struct Impl;
  explicit OffscreenContext(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace upanel::render

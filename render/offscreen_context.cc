#include "render/offscreen_context.h"

#include <dlfcn.h>

#include <cstring>
#include <vector>

// OSMesa and GL headers stay in this file (never in a public header, never in the solver).
#include <GL/osmesa.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

// --- The GL lookup shim (see the header): GLEW resolves entry points through these, and VTK
// calls glewInit, which the program answers first. ---------------------------------------------
namespace {

using GlProc = void (*)();
using GlxLookup = GlProc (*)(const unsigned char*);

GlProc LookUpGlEntryPoint(const unsigned char* name, const char* next_symbol) {
  if (name == nullptr) return nullptr;
  if (OSMesaGetCurrentContext() != nullptr)
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
  // No OSMesa context is current: this program may be drawing through GLX, so ask libGL.
  static const GlxLookup next_arb =
      reinterpret_cast<GlxLookup>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
  static const GlxLookup next_plain =
      reinterpret_cast<GlxLookup>(dlsym(RTLD_NEXT, "glXGetProcAddress"));
  const GlxLookup next = std::strcmp(next_symbol, "glXGetProcAddressARB") == 0 ? next_arb : next_plain;
  return next != nullptr ? next(name) : nullptr;
}

}  // namespace

extern "C" {
__attribute__((visibility("default"))) GlProc glXGetProcAddressARB(const unsigned char* name) {
  return LookUpGlEntryPoint(name, "glXGetProcAddressARB");
}
__attribute__((visibility("default"))) GlProc glXGetProcAddress(const unsigned char* name) {
  return LookUpGlEntryPoint(name, "glXGetProcAddress");
}

// glewInit first loads every GL entry point (through the lookup above), then initialises GLX and
// fails with GLEW_ERROR_NO_GLX_DISPLAY (4) -- or GLEW_ERROR_GLX_VERSION_11_ONLY (3) -- since an
// OSMesa context has no GLX display; VTK 9.1 treats any failure as fatal. While an OSMesa context
// is current those two results are reported as GLEW_OK (0): the GL part succeeded, and the
// GLX part is never used by a vtkGenericOpenGLRenderWindow. Otherwise libGLEW's answer stands.
__attribute__((visibility("default"))) unsigned int glewInit() {
  using Init = unsigned int (*)();
  static const Init next = reinterpret_cast<Init>(dlsym(RTLD_NEXT, "glewInit"));
  if (next == nullptr) return 1;  // GLEW_ERROR_NO_GL_VERSION
  const unsigned int result = next();
  if (OSMesaGetCurrentContext() != nullptr && (result == 3 || result == 4)) return 0;
  return result;
}
}

namespace upanel::render {

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  int width = 0, height = 0;
  // OSMesa draws the default framebuffer into this buffer (RGBA, bottom row first).
  std::vector<unsigned char> buffer;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkCallbackCommand> on_make_current, on_is_current, on_supports, on_is_direct;

  bool Current() {
    return OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height) == GL_TRUE;
  }

  ~Impl() {
    if (window != nullptr) {
      // VTK frees its GL resources while the context still exists.
      if (context != nullptr) Current();
      window->Finalize();
      window->RemoveAllObservers();
      window = nullptr;
    }
    if (context != nullptr) OSMesaDestroyContext(context);
  }
};

OffscreenContext::OffscreenContext(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OffscreenContext::~OffscreenContext() = default;

std::unique_ptr<OffscreenContext> OffscreenContext::Create(int width, int height,
                                                           std::string* error) {
  if (width <= 0 || height <= 0) {
    if (error) *error = "offscreen context: size must be positive, got " +
                        std::to_string(width) + "x" + std::to_string(height);
    return nullptr;
  }
  const int attributes[] = {OSMESA_FORMAT,          OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,      24,
                            OSMESA_STENCIL_BITS,    8,
                            OSMESA_PROFILE,         OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 2,
                            0};
  auto impl = std::make_unique<Impl>();
  impl->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl->context == nullptr) {
    if (error) *error = "offscreen context: OSMesaCreateContextAttribs failed (OpenGL 3.2 core)";
    return nullptr;
  }
  std::unique_ptr<OffscreenContext> self(new OffscreenContext(std::move(impl)));
  Impl& m = *self->impl_;
  if (!self->Resize(width, height, error)) return nullptr;
  int max_width = 0, max_height = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
  if (width > max_width || height > max_height) {
    if (error) *error = "offscreen context: " + std::to_string(width) + "x" +
                        std::to_string(height) + " exceeds OSMesa's maximum " +
                        std::to_string(max_width) + "x" + std::to_string(max_height);
    return nullptr;
  }

  m.window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  // The window's questions about "its" context, answered for the OSMesa one.
  m.on_make_current->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<OffscreenContext*>(client)->MakeCurrent();
  });
  m.on_make_current->SetClientData(self.get());
  m.on_is_current->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    *static_cast<bool*>(call) = OSMesaGetCurrentContext() == static_cast<Impl*>(client)->context;
  });
  m.on_is_current->SetClientData(&m);
  const auto answer_yes = [](vtkObject*, unsigned long, void*, void* call) {
    *static_cast<int*>(call) = 1;
  };
  m.on_supports->SetCallback(answer_yes);
  m.on_is_direct->SetCallback(answer_yes);
  m.window->AddObserver(vtkCommand::WindowMakeCurrentEvent, m.on_make_current);
  m.window->AddObserver(vtkCommand::WindowIsCurrentEvent, m.on_is_current);
  m.window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, m.on_supports);
  m.window->AddObserver(vtkCommand::WindowIsDirectEvent, m.on_is_direct);
  m.window->SetOwnContext(0);
  m.window->SetMultiSamples(0);
  m.window->SetSize(width, height);
  m.window->SetMapped(1);
  m.window->SetIsCurrent(true);
  m.window->SetReadyForRendering(true);
  // Frame() copies the finished frame into the display framebuffer, which ReadPixels reads.
  m.window->SetSwapBuffers(true);
  if (!m.window->InitializeFromCurrentContext()) {
    if (error) *error = "offscreen context: VTK could not initialise OpenGL on the OSMesa context";
    return nullptr;
  }
  return self;
}

bool OffscreenContext::MakeCurrent() { return impl_->Current(); }

bool OffscreenContext::Resize(int width, int height, std::string* error) {
  if (width <= 0 || height <= 0) {
    if (error) *error = "offscreen context: size must be positive";
    return false;
  }
  Impl& m = *impl_;
  m.width = width;
  m.height = height;
  m.buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!m.Current()) {
    if (error) *error = "offscreen context: OSMesaMakeCurrent failed for " +
                        std::to_string(width) + "x" + std::to_string(height);
    return false;
  }
  if (m.window != nullptr) m.window->SetSize(width, height);
  return true;
}

int OffscreenContext::width() const { return impl_->width; }
int OffscreenContext::height() const { return impl_->height; }
vtkRenderWindow* OffscreenContext::window() { return impl_->window; }

void OffscreenContext::Render() {
  MakeCurrent();
  impl_->window->Render();
}

bool OffscreenContext::ReadPixels(RgbImage* image, std::string* error) {
  if (!MakeCurrent()) {
    if (error) *error = "offscreen context: OSMesaMakeCurrent failed before read-back";
    return false;
  }
  const int w = impl_->width, h = impl_->height;
  vtkNew<vtkUnsignedCharArray> pixels;
  // front = 1 reads the display framebuffer, where VTK leaves the finished (resolved) frame.
  if (impl_->window->GetPixelData(0, 0, w - 1, h - 1, 1, pixels, 0) != 1 ||
      pixels->GetNumberOfTuples() != static_cast<vtkIdType>(w) * h) {
    if (error) *error = "offscreen context: reading the frame back failed";
    return false;
  }
  image->width = w;
  image->height = h;
  image->rgb.resize(static_cast<std::size_t>(w) * h * 3);
  const int components = pixels->GetNumberOfComponents();
  const unsigned char* in = pixels->GetPointer(0);
  for (int y = 0; y < h; ++y) {
    const unsigned char* row = in + static_cast<std::size_t>(h - 1 - y) * w * components;
    unsigned char* out = image->rgb.data() + static_cast<std::size_t>(y) * w * 3;
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) out[3 * x + c] = row[components * x + c];
  }
  return true;
}

std::string OffscreenContext::Description() {
  MakeCurrent();
  using GetString = const unsigned char* (*)(unsigned int);
  auto get = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
  if (get == nullptr) return "unknown";
  const unsigned char* renderer = get(GL_RENDERER);
  const unsigned char* version = get(GL_VERSION);
  std::string s = renderer ? reinterpret_cast<const char*>(renderer) : "unknown renderer";
  s += ", OpenGL ";
  s += version ? reinterpret_cast<const char*>(version) : "unknown version";
  return s;
}

}  // namespace upanel::render

// SceneRenderer: PNG pictures of one step -- the body surface coloured by Cp (or another
// per-panel quantity: SurfaceQuantity) with a labelled scalar bar, the wake as panel edges or vortex lines coloured by strength, a caption with the
// case name and time -- drawn offscreen (OffscreenContext, no display needed).
//
// Views (inertial axes, which are the body axes at t = 0: x aft, y starboard, z up):
//   top    looking down (-z), nose up in the picture, starboard to the right
//   front  looking aft from ahead (+x), starboard on the left
//   side   looking from port (+y), nose to the left
//   iso    looking aft, to starboard and down, from ahead-port-above
// The presets use a parallel projection fitted to the body and the wake near it (up to
// `wake_frame_lengths` body sizes of wake), in the part of the picture left free by the scalar
// bars and the caption. A given CameraPose replaces the preset and the fitting (perspective).
//
// One SceneRenderer keeps its context and pipeline between frames (only the data changes), which
// is what makes image sequences fast; it is not thread-safe.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/image.h"
#include "solver/simulation/snapshot.h"

namespace upanel::render {

enum class ViewPreset { kIso, kTop, kFront, kSide };
// "iso", "top", "front", "side"; false for anything else.
bool ParseViewPreset(const std::string& text, ViewPreset* view);
const char* ViewPresetName(ViewPreset view);

struct CameraPose {
  Vec3 position = Vec3(-5.0, -5.0, 5.0);  // [m], inertial
  Vec3 focal_point = Vec3::Zero();        // [m], inertial
  Vec3 view_up = Vec3::UnitZ();
  double view_angle_deg = 30.0;           // perspective view angle (vertical)
};

// "PX,PY,PZ,FX,FY,FZ[,UX,UY,UZ[,ANGLE_DEG]]": position, focal point, view up (default +z),
// view angle (default 30). False for anything else (also a zero up vector or coincident points).
bool ParseCameraPose(const std::string& text, CameraPose* pose);

// What the body surface is coloured by: Cp (on a thin sheet its jump dCp), each side's Cp of a
// sheet (Cp_upper on the normal's side), the doublet mu, the source sigma, or the transpiration
// velocity v_N (Eq. 11b: outward, zero off the patches). Cp keeps the range of its data; the
// others are centred on zero, so the neutral colour is 0 (for v_N: blue into the body at an
// inlet, red out of it at an exhaust).
enum class SurfaceQuantity { kCp, kCpUpper, kCpLower, kMu, kSigma, kTranspiration };
// "cp", "cp_upper", "cp_lower", "mu", "sigma", "vn" (SurfaceQuantityNames, in that order);
// false for anything else.
bool ParseSurfaceQuantity(const std::string& text, SurfaceQuantity* quantity);
const char* SurfaceQuantityName(SurfaceQuantity quantity);
std::vector<std::string> SurfaceQuantityNames();
// What figure captions call it ("Cp", "the transpiration velocity v_N (outward, m/s)", ...).
const char* SurfaceQuantityDescription(SurfaceQuantity quantity);

enum class WakeStyle { kHidden, kPanelEdges, kVortexLines };

// A colour range: automatic (from each frame's data) or fixed [min, max].
struct ScalarRange {
  bool automatic = true;
  double min = 0.0, max = 1.0;
  static ScalarRange Fixed(double lo, double hi) { return {false, lo, hi}; }
};

struct SceneOptions {
  int width = 1024, height = 768;              // [pixels]
  ViewPreset view = ViewPreset::kIso;
  std::optional<CameraPose> camera;            // replaces `view`
  SurfaceQuantity surface = SurfaceQuantity::kCp;
  ScalarRange surface_range;                   // of `surface`; automatic: [min, max] of the
                                               // frame (Cp) or +- max |value| (the others),
                                               // widened to round label steps
  bool scalar_bar = true;                      // labelled bar of `surface` on the right
  bool panel_edges = true;                     // draw the body's panel edges
  WakeStyle wake = WakeStyle::kPanelEdges;
  ScalarRange wake_range;                      // automatic: +- max |strength| of the frame
  bool wake_scalar_bar = true;                 // bar of the wake strength on the left
  double wake_frame_lengths = 1.5;             // wake framed up to this many body sizes behind
  std::string case_name;                       // caption: "<case>   t = ... s   step n"
  bool caption = true;
  std::string font_file;                       // empty: DejaVu Sans (text_style.h)
  Rgb background = {255, 255, 255};

  bool IsValid(std::string* error) const;
};

// A pixel rectangle, row 0 at the top: columns [x0, x1), rows [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

class SceneRenderer {
 public:
  // nullptr with a message for invalid options or when no offscreen context can be made.
  static std::unique_ptr<SceneRenderer> Create(SceneOptions options, std::string* error);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  bool Render(const SimulationSnapshot& snapshot, RgbImage* image, std::string* error);
  bool RenderPng(const SimulationSnapshot& snapshot, const std::string& path, std::string* error);

  // After a Render: the pixel an inertial point lands on (row 0 at the top, continuous).
  std::array<double, 2> ProjectToPixel(const Vec3& x_inertial) const;
  // Where the scalar bars are drawn (their whole box: colour bar, labels and title).
  PixelRect SurfaceBarRect() const;
  PixelRect WakeBarRect() const;
  // The surface quantity's range and colour map of the last frame; the colour before lighting.
  std::array<double, 2> SurfaceRange() const;
  Rgb SurfaceColour(double cp) const;
  const SceneOptions& options() const;
  // The OpenGL renderer of the context (e.g. "llvmpipe ...").
  std::string ContextDescription();

 private:
  struct Impl;
  explicit SceneRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace upanel::render

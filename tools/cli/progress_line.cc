#include "tools/cli/progress_line.h"

#include <cmath>

namespace upanel::cli {

namespace {

constexpr double kQuietStart = 1.0;  // [s] before the first draw
constexpr double kInterval = 0.25;   // [s] between draws

std::string Remaining(double seconds) {
  char buf[48];
  if (seconds < 100.0) {
    std::snprintf(buf, sizeof buf, "~%.0f s left", std::ceil(seconds));
  } else if (seconds < 6000.0) {
    std::snprintf(buf, sizeof buf, "~%.0f min left", std::ceil(seconds / 60.0));
  } else {
    std::snprintf(buf, sizeof buf, "~%.1f h left", seconds / 3600.0);
  }
  return buf;
}

}  // namespace

void ProgressLine::Update(const RunProgress& p) {
  latest_ = p;
  if (!enabled_ || p.elapsed_s < kQuietStart) return;
  if (drawn_ && p.elapsed_s - last_draw_s_ < kInterval) return;
  Draw(p);
}

void ProgressLine::Draw(const RunProgress& p) {
  const double per_step = p.step > 0 ? p.elapsed_s / p.step : 0.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "step %d/%d  wake %d  %.3g s/step  %s", p.step, p.steps,
                p.wake_elements, per_step, Remaining(per_step * (p.steps - p.step)).c_str());
  std::string line = buf;
  const size_t width = line.size();
  if (width < last_width_) line.append(last_width_ - width, ' ');  // clear a longer line
  std::fprintf(out_, "\r%s", line.c_str());
  std::fflush(out_);
  last_width_ = width;
  last_draw_s_ = p.elapsed_s;
  drawn_ = true;
}

void ProgressLine::Finish() {
  if (!drawn_) return;
  Draw(latest_);
  std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace upanel::cli

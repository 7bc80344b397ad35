// ProgressLine: the one-line progress display of `upanel run` on a terminal stream, e.g.
//   step 40/120  wake 1600  0.012 s/step  ~1 s left
// rewritten in place with '\r'. It stays silent for the first second of a run (short runs print
// nothing) and redraws at most four times a second.
#pragma once

#include <cstdio>
#include <string>

#include "solver/case_io/run_driver.h"

namespace upanel::cli {

class ProgressLine {
 public:
  ProgressLine(std::FILE* out, bool enabled) : out_(out), enabled_(enabled) {}
  // Called after every step; draws when due.
  void Update(const RunProgress& p);
  // Ends the line (with the final state drawn) if anything was drawn.
  void Finish();

 private:
  void Draw(const RunProgress& p);

  std::FILE* out_;
  bool enabled_;
  bool drawn_ = false;
  double last_draw_s_ = -1.0;
  size_t last_width_ = 0;
  RunProgress latest_;
};

}  // namespace upanel::cli

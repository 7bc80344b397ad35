// CheckpointTextWriter: builds the text of a checkpoint (format in run_checkpoint.h) line by
// line: a line is a key and its values separated by single spaces. Doubles are written in
// hexadecimal floating point ("0x1.91eb851eb851fp+1", "-0x0p+0"; std::to_chars' hex form behind
// an 0x), which reads back to the same bits on any machine and in any locale; integers in
// decimal; text in double quotes with \\, \" and \n escaped. The state writers
// (simulation_state_io.h, simulation_2d_state_io.h) and WriteRunCheckpoint are its callers;
// CheckpointTextReader reads what it writes.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "solver/geometry/vec.h"

namespace upanel {

class CheckpointTextWriter {
 public:
  // Starts a line with `key` (the previous line is ended).
  CheckpointTextWriter& Key(std::string_view key);
  CheckpointTextWriter& Int(long long value);
  CheckpointTextWriter& Real(double value);
  CheckpointTextWriter& Vector(const Vec3& v);  // three reals
  CheckpointTextWriter& Vector(const Vec2& v);  // two reals
  CheckpointTextWriter& Word(std::string_view word);  // no spaces, quotes or newlines
  CheckpointTextWriter& Text(std::string_view text);  // quoted

  // Whole lines: KEY COUNT v1 v2 ... (a Vec3 is three reals, a Vec2 two).
  void Reals(std::string_view key, std::span<const double> values);
  void Reals(std::string_view key, const Eigen::VectorXd& values);
  void Vectors(std::string_view key, std::span<const Vec3> values);
  void Vectors(std::string_view key, std::span<const Vec2> values);

  // The text so far, its last line ended.
  const std::string& text();

 private:
  void Separate();
  std::string text_;
  bool open_ = false;  // a line has been started and not ended
};

}  // namespace upanel

// CheckpointTextReader: reads the lines CheckpointTextWriter writes, in the order they were
// written, and fails with a CheckpointError that names the file, the line and what was expected:
//   PATH:LINE: expected `step` and an integer, got `stpe 12`
// A reader of a state (simulation_state_io.h) asks for each line by its key; the values on a
// line are taken one by one and End() checks that none is left over, so a line that is too long
// fails as surely as one that is too short.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "solver/geometry/vec.h"

namespace upanel {

class CheckpointTextReader {
 public:
  // `path` names the text in messages.
  CheckpointTextReader(std::string text, std::string path);

  // Starts the next line, which must begin with `key` (the previous one must have been ended).
  CheckpointTextReader& Key(std::string_view key);
  // The key of the next line, without taking it; empty at the end of the text.
  std::string PeekKey() const;
  long long Int(std::string_view what = "an integer");
  // An integer in [lo, hi].
  long long Int(long long lo, long long hi, std::string_view what);
  double Real();
  Vec3 Vector3();
  Vec2 Vector2();
  std::string Word(std::string_view what = "a word");
  std::string Text();
  // The line has no values left; it is done.
  void End();

  // Whole lines, as CheckpointTextWriter writes them: KEY COUNT values...
  std::vector<double> Reals(std::string_view key);
  Eigen::VectorXd RealVector(std::string_view key);
  std::vector<Vec3> Vectors3(std::string_view key);
  std::vector<Vec2> Vectors2(std::string_view key);

  bool AtEnd() const { return next_ >= text_.size(); }
  // Offset of the next line's first byte: the text before it is what has been read.
  std::size_t offset() const { return next_; }
  int line() const { return line_; }
  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }

  // Throws CheckpointError "PATH:LINE: expected WHAT, got GOT".
  [[noreturn]] void Fail(std::string_view expected, std::string_view got) const;
  [[noreturn]] void Fail(std::string_view expected) const;  // got: the current line

 private:
  std::string_view Token(std::string_view what);
  std::string_view Line() const;  // the current line, for messages

  std::string text_, path_;
  std::size_t line_start_ = 0, cursor_ = 0, line_end_ = 0, next_ = 0;
  int line_ = 0;
  bool open_ = false;
  std::string key_;
};

}  // namespace upanel

// CheckpointError: a checkpoint that cannot be read or does not belong to the run being resumed.
// The message is the whole diagnostic and starts with the file it is about,
//   OUT/checkpoint:LINE: expected WHAT, got WHAT
//   OUT/checkpoint: written for case hash X by upanel V; OUT/case.yaml now hashes to Y
// so a caller prints what() and nothing else. Thrown by the checkpoint readers (solver/checkpoint)
// and by PrepareResume before anything in the run folder is changed.
#pragma once

#include <stdexcept>
#include <string>

namespace upanel {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace upanel

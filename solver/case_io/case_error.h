// CaseError: a case file (or a --set override) that cannot be run as written. The message is
// the whole diagnostic, compiler style, so a caller prints what() and nothing else:
//   FILE:LINE:COLUMN: FIELD.PATH: expected WHAT, got WHAT
// (1-based line and column). An override names itself in place of the file position
// ("--set simulation.steps=0: simulation.steps: ..."), and a problem with no position in the
// file (a file that cannot be read, a body the solver rejects as a whole) gives FILE alone.
// Thrown by LoadCase and by RunCase before anything is written.
#pragma once

#include <stdexcept>
#include <string>

namespace upanel {

class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace upanel

// FitError: the one way the fit library says "no number". Thrown for too little data (under two
// whole cycles, no more points than parameters), a fit that does not converge, a singular or
// rank-deficient covariance, and unreadable or incomplete inputs (a missing column, a case file
// without the speed the normalisation needs). The message names the input and what was wrong, so
// a command can print it and exit non-zero; nothing in fit/ prints.
#pragma once

#include <stdexcept>
#include <string>

namespace upanel::fit {

class FitError : public std::runtime_error {
 public:
  explicit FitError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace upanel::fit

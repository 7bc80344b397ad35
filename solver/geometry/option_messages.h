// Helpers for the error messages of the geometry builders' IsValid() and of CheckMesh, shared so
// that every geometry message prints numbers the same way. Internal to solver/geometry.
#pragma once

#include <sstream>
#include <string>

namespace upanel::option_messages {

// Numbers in messages: six significant digits are enough to recognise a value and stay stable
// across platforms for the values the tests pin.
inline std::string Num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Stores `message` in *error (when given) and returns false, for IsValid(std::string* error).
inline bool Fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}

}  // namespace upanel::option_messages

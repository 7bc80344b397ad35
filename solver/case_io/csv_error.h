// CsvError: a table that cannot be read as upanel's CSV layout (csv_table.h). The message is the
// whole diagnostic, "FILE:LINE: what is wrong" (FILE alone when no line is at fault), so callers
// pass what() on unchanged or wrap it in their own error type.
#pragma once

#include <stdexcept>

namespace upanel {

class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace upanel

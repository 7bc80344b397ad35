// libFuzzer harness: the fit's history reader (fit::HistoryTable::Parse, through the project's
// CSV reader). A table it accepts is written back and must read back with the same names and
// row count (HistoryTable::Write promises the same format).
#include <sstream>

#include "fit/fit_error.h"
#include "fit/history_table.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace upanel;
  std::istringstream in(fuzz::Text(data, size));
  fit::HistoryTable table;
  try {
    table = fit::HistoryTable::Parse(in, "history.csv");
  } catch (const fit::FitError&) {
    return 0;
  }
  std::stringstream written;
  table.Write(written);
  try {
    const fit::HistoryTable again = fit::HistoryTable::Parse(written, "written.csv");
    fuzz::Require(again.names() == table.names() && again.rows() == table.rows(),
                  "a table written back reads back different");
  } catch (const fit::FitError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    fuzz::Require(false, "a table written back is refused");
  }
  return 0;
}

// libFuzzer harness: the motion table reader (MotionTable::FromCsv) and the motion it drives:
// the spline through the rows, evaluated before, inside and after the table's time span.
#include <sstream>
#include <stdexcept>

#include "solver/kinematics/motion.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace upanel;
  std::istringstream in(fuzz::Text(data, size));
  MotionOptions options;
  try {
    options.table = MotionTable::FromCsv(in, "fuzz.csv");
  } catch (const std::runtime_error&) {
    return 0;
  }
  const Motion motion(options);  // a table the reader accepted must make a motion
  const double t0 = options.table.time.front(), t1 = options.table.time.back();
  for (double t : {t0 - 1.0, t0, 0.5 * (t0 + t1), t1, t1 + 1.0}) (void)motion.At(t);
  return 0;
}

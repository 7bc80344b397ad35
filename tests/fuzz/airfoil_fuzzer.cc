// libFuzzer harness: the Selig airfoil reader (Airfoil::FromSelig) and what a case does with
// the contour it returns: resample it for a thick wing and take the mean line for a thin one.
#include <sstream>
#include <stdexcept>

#include "solver/geometry/airfoil.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace upanel;
  std::istringstream in(fuzz::Text(data, size));
  Airfoil a;
  try {
    a = Airfoil::FromSelig(in, "fuzz.dat");
  } catch (const std::runtime_error&) {
    return 0;
  }
  try {
    (void)a.Resampled(12, Spacing::kCosine);
    (void)a.MeanLine(8, Spacing::kUniform);
  } catch (const std::invalid_argument&) {
    // Documented for too few points or intervals; the reader has already refused short files.
    fuzz::Require(false, "an accepted airfoil file cannot be resampled");
  }
  return 0;
}

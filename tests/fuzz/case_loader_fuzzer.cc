// libFuzzer harness: the case loader (LoadCaseFromString) with --set overrides taken from the
// input (fuzz_input.h says how). A case it accepts is written back resolved and loaded again:
// WriteResolvedCase promises that the result gives the same solver inputs, so the second load
// must succeed with the same panel count.
#include <sstream>

#include "solver/case_io/case_error.h"
#include "solver/case_io/case_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace upanel;
  const auto [text, overrides] = fuzz::SplitOverrides(fuzz::Text(data, size));
  // The folder relative file names start in: one with no files, so `{file: ...}` and
  // `table: ...` refer to nothing and fail as a missing file would.
  const std::string path = "/nonexistent-upanel-fuzz/case.yaml";
  Case loaded;
  try {
    loaded = LoadCaseFromString(text, path, overrides);
  } catch (const CaseError&) {
    return 0;
  }
  std::ostringstream resolved;
  WriteResolvedCase(loaded, resolved);
  try {
    const Case again = LoadCaseFromString(resolved.str(), path);
    fuzz::Require(again.mesh.panels.size() == loaded.mesh.panels.size() &&
                      again.airfoil_2d.points.size() == loaded.airfoil_2d.points.size(),
                  "the resolved case builds another mesh");
  } catch (const CaseError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    fuzz::Require(false, "the resolved case of an accepted case is refused");
  }
  return 0;
}

// FuzzInput: what every harness in tests/fuzz does with libFuzzer's bytes, and the one way a
// harness reports a broken promise. Used only by the *_fuzzer.cc files beside it.
//
// A reader's documented errors (CaseError, FitError, std::runtime_error naming file:line) are
// answers, not findings; anything else that leaves a reader (another exception type, a crash,
// a sanitizer report, an allocation past libFuzzer's -malloc_limit_mb) is a finding. A property
// the reader promises beyond "does not crash" (a resolved case loads again, a table written back
// reads back the same) is checked with Require, which aborts so libFuzzer keeps the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace upanel::fuzz {

inline std::string Text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Aborts with `what` on stderr when `ok` is false: the fuzzer's crash, so it saves the input.
// (Harness code, not library code: printing and aborting are its job.)
inline void Require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz property violated: %s\n", what);
    std::abort();
  }
}

// Splits a case-loader input into the YAML text and its --set overrides: everything after the
// first line that is exactly "#--set" is one override per line. '#' starts a YAML comment, so a
// seed file stays a case file a person can run.
inline std::pair<std::string, std::vector<std::string>> SplitOverrides(const std::string& input) {
  constexpr std::string_view kMarker = "#--set\n";
  std::size_t at = std::string::npos;
  if (input.compare(0, kMarker.size(), kMarker) == 0) {
    at = 0;
  } else {
    const std::size_t found = input.find("\n#--set\n");
    if (found != std::string::npos) at = found + 1;
  }
  if (at == std::string::npos) return {input, {}};
  std::vector<std::string> overrides;
  std::size_t begin = at + kMarker.size();
  while (begin < input.size()) {
    std::size_t end = input.find('\n', begin);
    if (end == std::string::npos) end = input.size();
    if (end > begin) overrides.push_back(input.substr(begin, end - begin));
    begin = end + 1;
  }
  return {input.substr(0, at), overrides};
}

}  // namespace upanel::fuzz

// Fnv1a64: the 64-bit FNV-1a hash (Fowler, Noll and Vo; offset basis 14695981039346656037, prime
// 1099511628211), fed bytes incrementally. It fingerprints what a checkpoint must find unchanged
// when a run resumes: the resolved case.yaml, the streamed tables' prefixes, and the checkpoint's
// own text. It is not a cryptographic hash: it tells an edited file from the one that was written,
// it does not stop a forger. Written here because none of the project's dependencies (Eigen,
// yaml-cpp, nlohmann-json) exposes a stable byte hash and std::hash may differ between library
// builds, while the value is stored in files that outlive the binary.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace upanel {

class Fnv1a64 {
 public:
  void Update(std::string_view bytes);
  std::uint64_t value() const { return hash_; }
  // Sixteen lower-case hex digits.
  std::string Hex() const { return ToHex(hash_); }

  static std::uint64_t Of(std::string_view bytes);
  static std::string ToHex(std::uint64_t value);

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

}  // namespace upanel

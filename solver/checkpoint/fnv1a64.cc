#include "solver/checkpoint/fnv1a64.h"

#include <cstdio>

namespace upanel {

void Fnv1a64::Update(std::string_view bytes) {
  std::uint64_t h = hash_;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  hash_ = h;
}

std::uint64_t Fnv1a64::Of(std::string_view bytes) {
  Fnv1a64 h;
  h.Update(bytes);
  return h.value();
}

std::string Fnv1a64::ToHex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

}  // namespace upanel

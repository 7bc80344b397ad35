// Every render test runs with DISPLAY unset, before the first test: the images must come out
// with no X server (the offscreen context never asks for one).
#include <gtest/gtest.h>

#include <cstdlib>

namespace {

class NoDisplayEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { unsetenv("DISPLAY"); }
};

[[maybe_unused]] ::testing::Environment* const kNoDisplay =
    ::testing::AddGlobalTestEnvironment(new NoDisplayEnvironment);

}  // namespace

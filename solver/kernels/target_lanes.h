// TargetLanes and its accumulators: eight field points side by side, the unit of work of the
// SIMD kernels (vortex_segment_arrays.h, influence/multipole_lanes.h). Eight doubles fill one
// AVX-512 register or two AVX2 ones; the width is fixed, not taken from the CPU, so that a sum
// is the same whichever instruction set the run-time dispatch picks.
#pragma once

namespace upanel {

constexpr int kLanes = 8;

struct TargetLanes {
  double x[kLanes], y[kLanes], z[kLanes];  // [m]
};

struct VelocityLanes {
  double x[kLanes] = {}, y[kLanes] = {}, z[kLanes] = {};  // [m/s]
};

// Run-time dispatch of a SIMD kernel: GCC and Clang compile the function once per listed
// instruction set and pick one when the program loads (function multiversioning), so the build
// stays portable (no -march) and still uses AVX2 or AVX-512 where the CPU has them.
#if defined(__x86_64__) && defined(__has_attribute)
#if __has_attribute(target_clones)
#define UPANEL_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
#endif
#ifndef UPANEL_SIMD_CLONES
#define UPANEL_SIMD_CLONES
#endif

}  // namespace upanel

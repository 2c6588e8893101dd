#pragma once

#include <cstddef>

namespace hydestoc {

/// A common x86-64 core's sizes; any fixed values would do, these keep the
/// blocking near what Eigen tunes it for.
inline constexpr std::ptrdiff_t kPinnedL1 = 32 * 1024, kPinnedL2 = 1024 * 1024,
                                kPinnedL3 = 32 * 1024 * 1024;

/// Fixes the cache sizes that Eigen's matrix products block by. Eigen reads
/// them from the processor (cpuid) unless told, and the blocking decides the
/// order of a product's sums, so the same build gave other bits on a
/// processor with other caches: measured, the paper profile's 400-300
/// training changes with L1/L2 of 16 KiB/256 KiB against 48 KiB/1 MiB. With
/// these fixed, a product's bits depend on the build alone. Every Mlp's
/// constructor calls it (once per process, thread-safe), so no network's
/// product runs unpinned, in a tool, a test or any other program.
void pin_eigen_blocking();

}  // namespace hydestoc

#pragma once

namespace hydestoc {

/// Fixes the cache sizes that Eigen's matrix products block by. Eigen reads
/// them from the processor (cpuid) unless told, and the blocking decides the
/// order of a product's sums, so the same build gave other bits on a
/// processor with other caches: measured, the paper profile's 400-300
/// training changes with L1/L2 of 16 KiB/256 KiB against 48 KiB/1 MiB. With
/// these fixed, a product's bits depend on the build alone. Call before any
/// thread starts.
void pin_eigen_blocking();

}  // namespace hydestoc

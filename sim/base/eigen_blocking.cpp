#include "sim/base/eigen_blocking.h"

#include <Eigen/Core>

namespace hydestoc {

void pin_eigen_blocking() {
  // A common x86-64 core's sizes (32 KiB L1d, 1 MiB L2, 32 MiB L3); any
  // fixed values would do, these keep the blocking near what it tunes for.
  constexpr std::ptrdiff_t kL1 = 32 * 1024, kL2 = 1024 * 1024, kL3 = 32 * 1024 * 1024;
  Eigen::setCpuCacheSizes(kL1, kL2, kL3);
}

}  // namespace hydestoc

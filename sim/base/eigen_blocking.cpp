#include "sim/base/eigen_blocking.h"

#include <Eigen/Core>
#include <mutex>

namespace hydestoc {

void pin_eigen_blocking() {
  static std::once_flag once;
  std::call_once(once, [] { Eigen::setCpuCacheSizes(kPinnedL1, kPinnedL2, kPinnedL3); });
}

}  // namespace hydestoc

#pragma once

// Which host a process runs on, and its monotonic clock as the wire carries
// it. Members tell the clock their host (Hello) by the kernel's boot id:
// processes with one boot id share CLOCK_MONOTONIC, so a time one of them
// puts on the wire (a Tick's hold_at_us) means the same instant to the
// others; across hosts it means nothing.

#include <chrono>
#include <cstdint>
#include <string>

namespace hydestoc::bus {

/// /proc/sys/kernel/random/boot_id (36 characters); "" where it cannot be read.
std::string host_id();

/// steady_clock (CLOCK_MONOTONIC) in whole microseconds, and back.
std::int64_t monotonic_us(std::chrono::steady_clock::time_point t);
std::chrono::steady_clock::time_point from_monotonic_us(std::int64_t us);

}  // namespace hydestoc::bus

// Wall-clock time for the report's stage timings.
#pragma once

#include <chrono>

namespace sf {

// Seconds elapsed since t0 (steady clock).
inline double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace sf

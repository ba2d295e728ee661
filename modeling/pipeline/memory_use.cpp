#include "pipeline/memory_use.h"

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <fstream>

namespace sf {

void keepFreedMemoryForReuse() {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

namespace {

// Virtual and resident size of this process, in bytes; false where unknown.
bool processSize(double& virtual_bytes, double& resident_bytes) {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  if (!(statm >> pages_total >> pages_resident)) return false;
  const double page = static_cast<double>(sysconf(_SC_PAGESIZE));
  virtual_bytes = static_cast<double>(pages_total) * page;
  resident_bytes = static_cast<double>(pages_resident) * page;
  return true;
}

}  // namespace

double residentMegabytes() {
  double virtual_bytes = 0, resident_bytes = 0;
  return processSize(virtual_bytes, resident_bytes) ? resident_bytes / (1024.0 * 1024.0) : 0.0;
}

AddressSpaceCap::AddressSpaceCap(double budget_mb) {
  double virtual_bytes = 0, resident_bytes = 0;
  rlimit limit{};
  if (budget_mb <= 0 || !processSize(virtual_bytes, resident_bytes) || getrlimit(RLIMIT_AS, &limit) != 0) return;
  const double cap = virtual_bytes + budget_mb * 1024.0 * 1024.0;
  if (limit.rlim_max != RLIM_INFINITY && cap > static_cast<double>(limit.rlim_max)) return;
  previous_soft_ = limit.rlim_cur;
  limit.rlim_cur = static_cast<rlim_t>(cap);
  set_ = setrlimit(RLIMIT_AS, &limit) == 0;
}

AddressSpaceCap::~AddressSpaceCap() {
  rlimit limit{};
  if (!set_ || getrlimit(RLIMIT_AS, &limit) != 0) return;
  limit.rlim_cur = static_cast<rlim_t>(previous_soft_);
  setrlimit(RLIMIT_AS, &limit);
}

}  // namespace sf

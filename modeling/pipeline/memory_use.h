// The process's memory use, for the run's memory budget (PipelineOptions::memory_budget_mb).
#pragma once

namespace sf {

// Asks the C library to keep freed memory for the next allocations instead of giving it back to
// the system at once: glibc hands blocks over its threshold (128 kB at first) to mmap and returns
// them on free, so every stage's large vectors and factorizations fault in fresh pages (a tenth of
// the doctor bag's run; the boot's pipeline 290 -> 250 ms). Blocks under 256 MB then come from the
// heap, which is trimmed only past 512 MB free. For a process's main(), before the first run.
void keepFreedMemoryForReuse();

// Resident set size of this process in MB (2^20 bytes; Linux /proc/self/statm); 0 where unknown.
double residentMegabytes();

// While it lives, allocations that would take the process's address space more than
// `budget_mb` beyond its size at construction fail (std::bad_alloc, which runPipeline reports
// as memory-budget-exceeded): a stage that runs away between two budget checks is stopped
// too. Restores the previous limit on destruction. For one-run processes (the CLI): the limit
// is process-wide. Does nothing (and cannot fail) when budget_mb <= 0, the process's size is
// unknown, the cap would pass the hard limit, or setrlimit refuses it.
class AddressSpaceCap {
 public:
  explicit AddressSpaceCap(double budget_mb);
  ~AddressSpaceCap();
  AddressSpaceCap(const AddressSpaceCap&) = delete;
  AddressSpaceCap& operator=(const AddressSpaceCap&) = delete;

 private:
  bool set_ = false;
  unsigned long long previous_soft_ = 0;
};

}  // namespace sf

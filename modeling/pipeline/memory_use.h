// The process's memory use, for the run's memory budget (PipelineOptions::memory_budget_mb).
#pragma once

namespace sf {

// Resident set size of this process in MB (Linux /proc/self/statm); 0 where unknown.
double residentMegabytes();

// While it lives, allocations that would take the process's address space more than
// `budget_mb` beyond its size at construction fail (std::bad_alloc, which runPipeline reports
// as memory-budget-exceeded): a stage that runs away between two budget checks is stopped
// too. Restores the previous limit on destruction. For one-run processes (the CLI): the limit
// is process-wide.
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

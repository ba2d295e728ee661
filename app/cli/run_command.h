// The `run` and `validate` commands of sketchfold-cli (README, "Command line"; docs/report.md).
#pragma once

#include <string>

namespace sf::cli {

struct RunArgs {
  std::string project;
  std::string out_dir;
  int target_vertices = 0;
  int max_iterations = -1;
  int threads = 2;
  bool quiet = false;
  bool polish = false;  // the Ceres polish after the loop (PipelineOptions::polish)
  bool slit_notches = false;  // notches as slits, not V's (CuttingOptions::slit_notches)
  bool refine = false;  // the refinement toward the patterns (PipelineOptions::refine_iterations)
  bool suggest_seams = false;  // the report's suggested_seams (PipelineOptions::suggest_seams)
  bool auto_seams = false;  // suggest seams, add them, run again with them, write OUT/with-seams.sfold
  int time_limit_s = 600;  // the run stops with time-budget-exceeded after this long
  int memory_limit_mb = 8192;  // ... and with memory-budget-exceeded past this much memory
};

// Exit status: 0 success, 2 input rejected, 1 internal failure. report.json is always written.
int runCommand(const RunArgs& args);
int validateCommand(const std::string& project);

}  // namespace sf::cli

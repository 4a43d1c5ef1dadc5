#pragma once
// Running a scenario suite: expanding paths into a run list, sharding it, and running each
// scenario as its own `followsim run` process, N at a time (DESIGN.md: one process owns one EGL
// context, so parallel regressions use processes).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/regress_summary.h"

namespace followsim::tools {

// One entry of the run list.
struct RunJob {
  int index = 0;                  // position in the expanded, unsharded list
  std::string name;               // unique run name (the file's stem, "_2", "_3"... on a clash;
                                  // a sweep's runs "<that>@<variant>", scenarios/sweep.h)
  std::filesystem::path scenario; // the scenario file
  std::string variant;            // a sweep file's variant (passed as run --variant); empty otherwise
  nlohmann::json sweep;           // that variant's parameter values; null otherwise
};

// Expands files and folders (folders recursively, their *.yaml and *.yml files) into a run list
// sorted by path, duplicates removed. A file given by name is taken whatever its extension. A sweep
// file gives one run per variant, in expansion order, next to each other; a file that does not
// load gives one run (which fails, its log saying why).
// Throws std::invalid_argument naming a path that does not exist, or when nothing is found.
std::vector<RunJob> expandRunList(const std::vector<std::string>& paths);

// Shard I of N: "I/N" with 0 <= I < N.
struct Shard {
  int index = 0;
  int count = 1;
};

// Parses "I/N"; throws std::invalid_argument saying what is wrong.
Shard parseShard(const std::string& text);

// Every count-th job from index: the same list and shard always give the same jobs, and shards
// 0..N-1 together hold each job exactly once.
std::vector<RunJob> selectShard(const std::vector<RunJob>& jobs, const Shard& shard);

// How runJobs runs the processes.
struct PoolOptions {
  int jobs = 1;                     // processes at a time, >= 1
  double timeout_s = 0;             // per run; <= 0: 60 s + 20 x the scenario's duration
  std::string tracker;              // passed on as --tracker when not empty
  std::filesystem::path out_dir;    // each run writes to out_dir/<name>/
  std::filesystem::path executable; // the followsim binary to exec (regress: /proc/self/exe)
  bool progress = false;            // draw a progress line on stderr
};

// Runs every job as `executable run SCENARIO --out out_dir/<name> [--variant V] [--tracker T]` with stdout and
// stderr in out_dir/<name>/log.txt, options.jobs at a time; kills a run that exceeds its time limit.
// Returns one outcome per job, in job order; a run that fails to start, crashes or times out is
// an outcome, not an exception. Throws std::runtime_error when a run folder cannot be created.
// On SIGINT or SIGTERM it stops the running processes and throws std::runtime_error.
std::vector<RunOutcome> runJobs(const std::vector<RunJob>& jobs, const PoolOptions& options);

}  // namespace followsim::tools

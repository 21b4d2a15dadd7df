// Which part of the job list this process renders: --shard I/N, else a Kubernetes Indexed Job
// (JOB_COMPLETION_INDEX with --shard-count or FACET_SHARD_COUNT), else a Slurm job array
// (SLURM_ARRAY_TASK_ID, _MIN, _STEP, _MAX, _COUNT), else everything. Job k belongs to shard
// k mod N, so every shard gets a similar mix of a sweep.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace facet::batch {

struct Shard {
  int index = 0;  // 0 .. count - 1
  int count = 1;
  std::string origin;  // how it was chosen, for the summary ("" when not sharded)

  bool owns(std::size_t jobIndex) const {
    return jobIndex % static_cast<std::size_t>(count) == static_cast<std::size_t>(index);
  }
};

// Reads an environment variable (std::getenv in the tool; a map in tests).
using Environment = std::function<std::optional<std::string>(const std::string& name)>;

// Throws InputError ("<command line>" or "<environment>", naming the flag or variable).
Shard chooseShard(const std::optional<std::string>& shardFlag,
                  const std::optional<std::string>& shardCountFlag, const Environment& environment);

Environment processEnvironment();

}  // namespace facet::batch

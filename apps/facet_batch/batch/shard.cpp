#include "batch/shard.hpp"

#include <cstdint>
#include <cstdlib>
#include <limits>

#include "facet/errors.hpp"

namespace facet::batch {
namespace {

constexpr long long kMaxShards = 1'000'000;

// A whole non-negative decimal number, or nullopt.
std::optional<long long> wholeNumber(const std::string& text) {
  if (text.empty() || text.size() > 12) return std::nullopt;
  long long value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  return value;
}

long long requireNumber(const std::string& source, const std::string& name,
                        const std::string& text) {
  const auto value = wholeNumber(text);
  if (!value) throw InputError(source, name, text, "expected a whole number >= 0");
  return *value;
}

Shard checked(long long index, long long count, const std::string& source, const std::string& name,
              const std::string& value, std::string origin) {
  if (count < 1 || count > kMaxShards)
    throw InputError(source, name, value,
                     "the shard count must be in [1, " + std::to_string(kMaxShards) + "]");
  if (index >= count)
    throw InputError(source, name, value,
                     "shard " + std::to_string(index) + " of " + std::to_string(count) +
                         ": the index must be in [0, " + std::to_string(count - 1) +
                         "] (shards count from 0)");
  return {static_cast<int>(index), static_cast<int>(count), std::move(origin)};
}

}  // namespace

Shard chooseShard(const std::optional<std::string>& shardFlag,
                  const std::optional<std::string>& shardCountFlag,
                  const Environment& environment) {
  const std::string commandLine = "<command line>";
  const std::string env = "<environment>";
  if (shardFlag) {
    const std::string& text = *shardFlag;
    const auto slash = text.find('/');
    const auto index =
        slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(0, slash));
    const auto count =
        slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(slash + 1));
    if (!index || !count)
      throw InputError(commandLine, "--shard", text,
                       "expected I/N: render the I-th of N parts, I from 0 (e.g. 0/4)");
    return checked(*index, *count, commandLine, "--shard", text, "--shard " + text);
  }

  if (const auto completion = environment("JOB_COMPLETION_INDEX")) {
    const long long index = requireNumber(env, "JOB_COMPLETION_INDEX", *completion);
    std::optional<std::string> countText = shardCountFlag;
    std::string countName = "--shard-count";
    std::string countSource = commandLine;
    if (!countText) {
      countText = environment("FACET_SHARD_COUNT");
      countName = "FACET_SHARD_COUNT";
      countSource = env;
    }
    if (!countText)
      throw InputError(env, "JOB_COMPLETION_INDEX", *completion,
                       "a Kubernetes Indexed Job does not tell its size: give --shard-count N or "
                       "set FACET_SHARD_COUNT to the Job's completions");
    const long long count = requireNumber(countSource, countName, *countText);
    return checked(index, count, env, "JOB_COMPLETION_INDEX", *completion,
                   "JOB_COMPLETION_INDEX=" + *completion + " of " + *countText);
  }
  if (shardCountFlag)
    throw InputError(commandLine, "--shard-count", *shardCountFlag,
                     "only used with JOB_COMPLETION_INDEX (a Kubernetes Indexed Job); with "
                     "--shard give I/N");

  if (const auto task = environment("SLURM_ARRAY_TASK_ID")) {
    const long long id = requireNumber(env, "SLURM_ARRAY_TASK_ID", *task);
    const auto countText = environment("SLURM_ARRAY_TASK_COUNT");
    if (!countText)
      throw InputError(env, "SLURM_ARRAY_TASK_COUNT", "(missing)",
                       "SLURM_ARRAY_TASK_ID is set but the array's size is not");
    const long long count = requireNumber(env, "SLURM_ARRAY_TASK_COUNT", *countText);
    const auto minText = environment("SLURM_ARRAY_TASK_MIN");
    const long long min = minText ? requireNumber(env, "SLURM_ARRAY_TASK_MIN", *minText) : 0;
    const auto stepText = environment("SLURM_ARRAY_TASK_STEP");
    const long long step = stepText ? requireNumber(env, "SLURM_ARRAY_TASK_STEP", *stepText) : 1;
    if (step < 1) throw InputError(env, "SLURM_ARRAY_TASK_STEP", *stepText, "must be >= 1");
    if (id < min || (id - min) % step != 0)
      throw InputError(env, "SLURM_ARRAY_TASK_ID", *task,
                       "not in the array " + std::to_string(min) + ", " +
                           std::to_string(min + step) + ", ... (SLURM_ARRAY_TASK_MIN, _STEP)");
    if (const auto maxText = environment("SLURM_ARRAY_TASK_MAX")) {
      const long long max = requireNumber(env, "SLURM_ARRAY_TASK_MAX", *maxText);
      if (count < 1 || min + (count - 1) * step != max)
        throw InputError(env, "SLURM_ARRAY_TASK_COUNT", *countText,
                         "the array " + std::to_string(min) + "-" + std::to_string(max) + ":" +
                             std::to_string(step) + " is not evenly spaced with " + *countText +
                             " tasks (a list such as --array=1,5,7?); use --array=0-" +
                             std::to_string(count - 1) + " or --shard I/N");
    }
    return checked((id - min) / step, count, env, "SLURM_ARRAY_TASK_ID", *task,
                   "SLURM_ARRAY_TASK_ID=" + *task + " of " + *countText);
  }
  return {};
}

Environment processEnvironment() {
  return [](const std::string& name) -> std::optional<std::string> {
    const char* value = std::getenv(name.c_str());
    if (value == nullptr) return std::nullopt;
    return std::string(value);
  };
}

}  // namespace facet::batch

// The files a batch writes: is an output already complete (so a resumed run skips it), the
// temporaries a killed run left behind, and whether every output folder can be written.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "batch/job.hpp"

namespace facet::batch {

enum class OutputState {
  Missing,     // no file at the path
  Complete,    // a regular file that decodes in full with the job's width and height
  Incomplete,  // anything else: it is rendered again and replaced
};

struct OutputCheck {
  OutputState state = OutputState::Missing;
  std::string why;  // for Incomplete
};

OutputCheck checkOutput(const Job& job);

// Removes ".tmp-<pid>-<name>" files (writeImage's temporaries, left by a killed run) beside the
// given outputs, for those outputs' names only. Returns how many were removed.
std::size_t removeStaleTemporaries(const std::vector<const Job*>& jobs);

// Creates every output folder and proves it writable by creating and removing a file in it.
// Throws InputError naming the job file, the first job writing there and its output.
void prepareOutputFolders(const std::string& source, const std::vector<const Job*>& jobs);

}  // namespace facet::batch

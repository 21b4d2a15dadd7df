#include "batch/outputs.hpp"

#include <unistd.h>

#include <fcntl.h>
#include <cerrno>
#include <cstring>
#include <map>
#include <set>
#include <system_error>

#include "facet/errors.hpp"

namespace facet::batch {

OutputCheck checkOutput(const Job& job) {
  std::error_code error;
  const auto status = std::filesystem::symlink_status(job.output, error);
  if (error || status.type() == std::filesystem::file_type::not_found) return {};
  if (status.type() != std::filesystem::file_type::regular)
    return {OutputState::Incomplete, "not a regular file"};
  try {
    const Image image = readImage(job.output);
    if (image.width != job.settings.width || image.height != job.settings.height)
      return {OutputState::Incomplete,
              std::to_string(image.width) + "x" + std::to_string(image.height) + ", the job is " +
                  std::to_string(job.settings.width) + "x" + std::to_string(job.settings.height)};
    const bool isFloat = job.settings.format == OutputFormat::Rgba32F;
    if (isFloat != (image.format == OutputFormat::Rgba32F))
      return {OutputState::Incomplete,
              isFloat ? "8-bit, the job is float" : "float, the job is 8-bit"};
  } catch (const std::exception& e) {
    return {OutputState::Incomplete, e.what()};
  }
  return {OutputState::Complete, ""};
}

std::size_t removeStaleTemporaries(const std::vector<const Job*>& jobs) {
  std::map<std::filesystem::path, std::set<std::string>> names;
  for (const Job* job : jobs)
    names[job->output.parent_path()].insert(job->output.filename().string());
  std::size_t removed = 0;
  for (const auto& [folder, files] : names) {
    std::error_code error;
    std::filesystem::directory_iterator it(folder, error);
    if (error) continue;  // not there yet: nothing left behind
    for (; it != std::filesystem::directory_iterator(); it.increment(error)) {
      if (error) break;
      const std::string name = it->path().filename().string();
      if (name.rfind(".tmp-", 0) != 0) continue;
      std::size_t i = 5;
      while (i < name.size() && name[i] >= '0' && name[i] <= '9') ++i;
      if (i == 5 || i >= name.size() || name[i] != '-') continue;
      if (!files.count(name.substr(i + 1))) continue;
      std::error_code ignored;
      if (std::filesystem::remove(it->path(), ignored)) ++removed;
    }
  }
  return removed;
}

void prepareOutputFolders(const std::string& source, const std::vector<const Job*>& jobs) {
  std::map<std::filesystem::path, const Job*> folders;
  for (const Job* job : jobs) folders.emplace(job->output.parent_path(), job);
  for (const auto& [folder, job] : folders) {
    const std::string field = job->label + ": output";
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error)
      throw InputError(source, field, job->output.string(),
                       "cannot create the folder " + folder.string() + ": " + error.message());
    const std::filesystem::path probe =
        folder / (".facet-batch-probe-" + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int code = errno;
      throw InputError(
          source, field, job->output.string(),
          "cannot write in the folder " + folder.string() + ": " + std::strerror(code));
    }
    ::close(fd);
    ::unlink(probe.c_str());
  }
}

}  // namespace facet::batch

// The sweep's results file, opened for appending (O_APPEND): what a rerun resumes from. Writers
// take turns (the sweep holds a lock around append), so each line goes in whole.
#pragma once

#include <string>

namespace corca::cli {

class ResultsFile {
 public:
  // Opens (creating) `path` for appending; throws std::runtime_error when it cannot.
  explicit ResultsFile(const std::string& path);
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  // Writes all of `data` in as few writes as the kernel allows; false (errno set) on failure.
  bool append(const std::string& data);

 private:
  int fd_;
};

}  // namespace corca::cli

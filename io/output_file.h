// Writing an output file so that a failure is never silent and never half-done (issue 24,
// item 1): the content goes to a temporary file beside the target, is flushed and checked, and
// only then renamed over the target. A target that exists and is not a regular file (/dev/null,
// a FIFO) is written in place: renaming over it would replace the device.
#pragma once

#include <string>
#include <vector>

namespace corca::io {

// Before a run: throws std::runtime_error "cannot write PATH: ..." when the target is a
// directory, or its directory does not exist or is not writable, so that a typo fails at once
// instead of after a long run.
void checkOutputPath(const std::string& path);

// Whether two paths name the same file (the same inode where both exist, else the same
// normalised absolute path).
bool sameFile(const std::string& a, const std::string& b);

class OutputFile {
 public:
  explicit OutputFile(std::string path);
  ~OutputFile();  // removes the temporary file unless commit() succeeded
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& path() const { return path_; }
  // Where the writer writes; its own flush and close must have succeeded before commit().
  const std::string& tempPath() const { return temp_; }
  // Renames the temporary file over the target; throws std::runtime_error naming the target.
  void commit();

 private:
  std::string path_;
  std::string temp_;
  bool inPlace_ = false;
  bool committed_ = false;
};

// Writes (replaces) the file through an OutputFile; throws std::runtime_error naming the path on
// any failure, the final flush and close included.
void writeFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace corca::io

#include "io/output_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace corca::io {
namespace {

namespace fs = std::filesystem;

std::runtime_error cannotWrite(const std::string& path, const std::string& why) {
  return std::runtime_error("cannot write " + path + ": " + why);
}

fs::path directoryOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

bool existsNonRegular(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

}  // namespace

void checkOutputPath(const std::string& path) {
  if (path.empty()) throw cannotWrite(path, "empty path");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw cannotWrite(path, "it is a directory");
  if (existsNonRegular(path)) return;  // a device or FIFO: written in place
  const fs::path dir = directoryOf(path);
  if (!fs::is_directory(dir, ec))
    throw cannotWrite(path, "directory " + dir.string() + " does not exist");
  // The temporary file is made in that directory, so it must be writable even when the target
  // itself exists.
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw cannotWrite(path, std::string("directory ") + dir.string() + ": " + std::strerror(errno));
}

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(fs::absolute(a), ec) == fs::weakly_canonical(fs::absolute(b), ec);
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  inPlace_ = existsNonRegular(path_);
  if (inPlace_) {
    temp_ = path_;
    return;
  }
  static std::atomic<int> counter{0};
  const fs::path target(path_);
  // Hidden and unique per process and file, in the target's directory so rename() stays atomic.
  // Appended piecewise: GCC 12 warns (-Wrestrict, falsely) on "." + std::string.
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(counter++);
  temp_ = (directoryOf(path_) / name).string();
}

OutputFile::~OutputFile() {
  if (!committed_ && !inPlace_) std::remove(temp_.c_str());
}

void OutputFile::commit() {
  if (!inPlace_ && std::rename(temp_.c_str(), path_.c_str()) != 0)
    throw cannotWrite(path_, std::strerror(errno));
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  OutputFile out(path);
  errno = 0;
  std::FILE* file = std::fopen(out.tempPath().c_str(), "wb");
  if (!file) throw cannotWrite(path, std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const bool flushed = std::fflush(file) == 0;
  // fclose flushes what is left, so a full disk may only show here.
  const bool closed = std::fclose(file) == 0;
  if (!written || !flushed || !closed) throw cannotWrite(path, std::strerror(errno));
  out.commit();
}

}  // namespace corca::io

#include "io/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "common/map/input_error.h"

namespace corca::io {
namespace {

struct InputCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::string tooLarge(std::uintmax_t maxBytes) {
  return "file is larger than " + std::to_string(maxBytes) + " bytes";
}

}  // namespace

void checkInputFile(const std::string& path, std::uintmax_t maxBytes) {
  struct stat st {};
  errno = 0;
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(path, 0, std::string("cannot read file: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path, 0, "cannot read file: it is a directory");
  if (!S_ISREG(st.st_mode))
    throw InputError(path, 0, "not a regular file (a FIFO, device or socket)");
  if (static_cast<std::uintmax_t>(st.st_size) > maxBytes)
    throw InputError(path, 0, tooLarge(maxBytes));
}

std::string readInputFile(const std::string& path, std::uintmax_t maxBytes) {
  checkInputFile(path, maxBytes);
  errno = 0;
  std::unique_ptr<std::FILE, InputCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path, 0, std::string("cannot read file: ") + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
    if (text.size() + n > maxBytes) throw InputError(path, 0, tooLarge(maxBytes));
    text.append(buffer, n);
  }
  if (std::ferror(file.get()) != 0)
    throw InputError(path, 0, std::string("cannot read file: ") + std::strerror(errno));
  return text;
}

}  // namespace corca::io

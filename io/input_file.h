// Reading an input file with bounds (issue 24, item 1): only regular files are read, and no more
// than a stated number of bytes, so a FIFO, a device such as /dev/zero or a runaway file given
// for a map, scenario, config, plan, record or setup cache ends in one InputError instead of a
// read without end.
#pragma once

#include <cstdint>
#include <string>

namespace corca::io {

// The most any corca input may hold. The largest real inputs are records (200 agents over 30000
// steps take about 55 MB); a 4 GiB bound leaves room for longer runs, and beyond it a reader
// would need that much memory anyway.
inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{4} << 30;

// Throws InputError(path, 0, ...) unless path names a regular file (symlinks followed) of at most
// maxBytes bytes: "cannot read file: <errno text>", "not a regular file (a FIFO, device or
// socket)", "file is larger than ... bytes".
void checkInputFile(const std::string& path, std::uintmax_t maxBytes = kMaxInputBytes);

// The whole file after checkInputFile; a file that grows past maxBytes while it is read is
// refused the same way.
std::string readInputFile(const std::string& path, std::uintmax_t maxBytes = kMaxInputBytes);

}  // namespace corca::io

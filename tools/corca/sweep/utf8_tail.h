// The tail of a child's stderr as valid UTF-8: Protobuf refuses to print a string that is not,
// and a child's stderr need not be.
#pragma once

#include <cstddef>
#include <string>

namespace corca::cli {

// The last `keep` bytes of `text` or fewer, starting at a character boundary, with every byte that
// is not part of a well-formed UTF-8 sequence replaced by '?'.
std::string validUtf8Tail(const std::string& text, std::size_t keep);

}  // namespace corca::cli

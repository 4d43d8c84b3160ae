// Base64 (RFC 4648, with padding) for binary data embedded in text files: the replay viewer
// carries its typed arrays this way because a page opened from disk cannot fetch side files.
#pragma once

#include <string>
#include <string_view>

namespace corca::cli {

std::string base64Encode(std::string_view bytes);

}  // namespace corca::cli

#include "tools/corca/sweep/utf8_tail.h"

namespace corca::cli {
namespace {

bool continuation(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// The length of the sequence a lead byte starts, 0 when it cannot start one.
std::size_t sequenceLength(char lead) {
  const auto c = static_cast<unsigned char>(lead);
  return c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
}

}  // namespace

std::string validUtf8Tail(const std::string& text, std::size_t keep) {
  std::size_t begin = text.size() > keep ? text.size() - keep : 0;
  while (begin < text.size() && continuation(text[begin])) ++begin;
  std::string tail = text.substr(begin);
  for (std::size_t i = 0; i < tail.size();) {
    const std::size_t length = sequenceLength(tail[i]);
    bool ok = length > 0 && i + length <= tail.size();
    for (std::size_t k = 1; ok && k < length; ++k) ok = continuation(tail[i + k]);
    if (!ok) {
      tail[i++] = '?';
    } else {
      i += length;
    }
  }
  return tail;
}

}  // namespace corca::cli

// Checks that a call throws the InputError a bad input must give: naming its source and line,
// with every needle in its message.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "common/map/input_error.h"

namespace corca::test {

inline void expectInputError(const std::function<void()>& f, const std::string& source, int line,
                             const std::vector<std::string>& needles) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError containing '" << needles.front() << "'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), source) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(source), std::string::npos) << e.what();
    for (const std::string& n : needles) {
      EXPECT_NE(e.message().find(n), std::string::npos) << "'" << n << "' in " << e.what();
    }
  }
}

inline void expectInputError(const std::function<void()>& f, const std::string& source, int line,
                             const std::string& needle) {
  expectInputError(f, source, line, std::vector<std::string>{needle});
}

}  // namespace corca::test

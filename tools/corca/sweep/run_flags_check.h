// The flags after `corca sweep ... --` go to every child run: checked once, so that a typo fails
// the sweep rather than every run, and refused where the sweep sets them itself.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace corca::cli {

// False, with the reason written to `err`, when `args` are not run parameters the sweep may pass
// on. Throws what ParamFlags::resolve throws for a bad value or --config file, once, here.
bool checkRunFlags(const std::vector<std::string>& args, std::ostream& err);

}  // namespace corca::cli

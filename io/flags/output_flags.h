// The output paths of a command, checked before anything runs (issue 24, item 1): a typo in an
// output's directory fails at once, not after a long run; an output may not name an input or
// another output; a picture's kind must be known from its extension.
#pragma once

#include <string>
#include <vector>

namespace corca::flags {

struct OutputPath {
  std::string flag;  // "--record", "-o"
  std::string path;  // empty: not asked for, skipped
};

// Throws UsageError (exit 2) for an output that names one of `inputs` (the --map, --scen,
// --config or --plan file, a record read) or another output, and std::runtime_error "cannot
// write ..." (exit 4) for one that cannot be written (io::checkOutputPath).
void checkOutputs(const std::vector<OutputPath>& outputs, const std::vector<std::string>& inputs);

// Throws UsageError "FLAG: a picture must end in .png or .svg: PATH" unless it does (or is empty).
void checkPicturePath(const OutputPath& picture);

}  // namespace corca::flags

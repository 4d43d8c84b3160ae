#include "io/flags/output_flags.h"

#include "io/flags/usage.h"
#include "io/output_file.h"

namespace corca::flags {

void checkOutputs(const std::vector<OutputPath>& outputs, const std::vector<std::string>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const OutputPath& out = outputs[i];
    if (out.path.empty()) continue;
    for (const std::string& input : inputs)
      if (!input.empty() && io::sameFile(out.path, input))
        throw UsageError(out.flag + ": " + out.path +
                         " is an input of this command; it would be "
                         "overwritten");
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].path.empty() && io::sameFile(out.path, outputs[j].path))
        throw UsageError(out.flag + ": " + out.path + " is also the output of " + outputs[j].flag);
    io::checkOutputPath(out.path);
  }
}

void checkPicturePath(const OutputPath& picture) {
  if (picture.path.empty() || picture.path.ends_with(".png") || picture.path.ends_with(".svg"))
    return;
  throw UsageError(picture.flag + ": a picture must end in .png or .svg: " + picture.path);
}

}  // namespace corca::flags

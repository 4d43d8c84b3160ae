// `corca render`: one frame of a recorded run as PNG or SVG.
#include <cstdio>

#include "io/flags/output_flags.h"
#include "tools/corca/command.h"
#include "tools/corca/render.h"

namespace corca::cli {

Command addRenderCommand(CLI::App& parent) {
  auto record = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<RenderOptions>();
  Command c;
  c.app = parent.add_subcommand("render", "Draw a frame of a run record as PNG or SVG");
  c.app->add_option("record", *record, "Run record written by corca run --record")
      ->required()
      ->check(CLI::ExistingFile);
  c.app->add_option("-o,--output", *out, "Output picture (.png or .svg)")->required();
  c.app->add_option("--frame", options->frame, "Step to draw (default: the last)")
      ->check(CLI::NonNegativeNumber);
  c.app->add_flag("!--no-trails", options->trails, "Do not draw trajectories");
  c.run = [record, out, options] {
    flags::checkPicturePath({"-o", *out});
    flags::checkOutputs({{"-o", *out}}, {*record});
    renderRecord(*record, *out, *options);
    std::printf("wrote %s\n", out->c_str());
    return kExitOk;
  };
  return c;
}

}  // namespace corca::cli

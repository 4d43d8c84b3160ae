// `corca replay`: a recorded run as one self-contained HTML page that animates it, or one frame
// of it as a picture (the same renderer as `corca run --picture` and `corca render`).
#include <cstdio>
#include <stdexcept>

#include "io/flags/output_flags.h"
#include "io/output_file.h"
#include "tools/corca/command.h"
#include "tools/corca/render.h"
#include "tools/corca/replay_data.h"
#include "tools/corca/replay_viewer_html.h"

namespace corca::cli {
namespace {

void writeReplayPage(const std::string& record, const std::string& out,
                     const ReplayBudget& budget) {
  // The data is built first: a bad record leaves no half-written page behind.
  const std::string data = replayJson(record, budget);
  const std::string page = kReplayViewerHtml;
  const std::string marker = "@@CORCA_REPLAY_DATA@@";
  const auto at = page.find(marker);
  if (at == std::string::npos) throw std::logic_error("replay viewer template lacks its marker");
  io::writeFileAtomically(out, page.substr(0, at) + data + page.substr(at + marker.size()));
}

}  // namespace

Command addReplayCommand(CLI::App& parent) {
  auto record = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto frame = std::make_shared<std::int64_t>(-1);
  auto budget = std::make_shared<ReplayBudget>();
  auto trails = std::make_shared<bool>(true);
  Command c;
  c.app = parent.add_subcommand(
      "replay", "Write a run record as an HTML page that plays it, or one frame as PNG or SVG");
  c.app->add_option("record", *record, "Run record written by corca run --record")
      ->required()
      ->check(CLI::ExistingFile);
  c.app->add_option("-o,--output", *out, "run.html (the player), or frame.png / frame.svg")
      ->required();
  c.app->add_option("--frame", *frame, "With a .png or .svg output: the step to draw (the last)")
      ->check(CLI::NonNegativeNumber);
  c.app
      ->add_option("--max-frames", budget->maxFrames,
                   "Page: keep at most this many frames (0: as many as fit about 15 MB)")
      ->check(CLI::NonNegativeNumber);
  c.app->add_flag("!--no-trails", *trails, "Picture: do not draw trajectories");
  c.run = [record, out, frame, budget, trails] {
    flags::checkOutputs({{"-o", *out}}, {*record});
    if (out->ends_with(".png") || out->ends_with(".svg")) {
      renderRecord(*record, *out, RenderOptions{*frame, *trails});
    } else if (out->ends_with(".html") || out->ends_with(".htm")) {
      if (*frame >= 0) throw flags::UsageError("--frame is for a .png or .svg output, not a page");
      writeReplayPage(*record, *out, *budget);
    } else {
      throw flags::UsageError("output must end in .html, .png or .svg: " + *out);
    }
    std::printf("wrote %s\n", out->c_str());
    return kExitOk;
  };
  return c;
}

}  // namespace corca::cli

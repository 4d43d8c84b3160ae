#include "tools/corca/sweep/run_flags_check.h"

#include <CLI/CLI.hpp>
#include <utility>

#include "io/flags/param_flags.h"

namespace corca::cli {

bool checkRunFlags(const std::vector<std::string>& args, std::ostream& err) {
  CLI::App probe{"corca run flags"};
  if (!args.empty() && (args.front().empty() || args.front()[0] != '-')) {
    err << "corca sweep: unexpected argument '" << args.front()
        << "' (flags for every run go after --)\n";
    return false;
  }
  flags::ParamFlags params;
  params.addTo(probe);
  params.addFaultTo(probe);
  // CLI11 takes its arguments last first.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    probe.parse(reversed);
  } catch (const CLI::ParseError& e) {
    err << "corca sweep: run flags after --: " << e.what()
        << " (only run parameters such as --radius or --config; the sweep sets --map, "
           "--scen, --agents, --algo, --max-steps and --json itself)\n";
    return false;
  }
  for (const auto& [own, instead] :
       {std::pair{"--algo", "--algos"}, {"--max-steps", "--max-steps"}}) {
    if (probe.count(own) > 0) {
      err << "corca sweep: give " << own << " as " << instead << " before --, not as a run flag\n";
      return false;
    }
  }
  params.resolve();
  params.faultSpec();
  return true;
}

}  // namespace corca::cli

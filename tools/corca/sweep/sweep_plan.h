// What a sweep is: its definition (from flags and/or a sweep file), its expansion into single
// runs in a fixed order, and which of those runs an earlier, interrupted sweep already recorded.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace corca::cli {

inline constexpr const char* kDefaultScenPattern = "data/scens/{map}-random-{i}.scen";

struct SweepSpec {
  std::vector<std::string> maps;  // paths
  std::string scenPattern = kDefaultScenPattern;
  std::map<std::string, std::string> scenPatternByStem;  // overrides per map file stem
  std::vector<int> agents;
  std::vector<int> instances;
  std::vector<std::string> algos;
  int jobs = 0;  // 0: one per core
  double timeLimit = 600.0;
  std::optional<std::int64_t> maxSteps;
  std::string runtime = "inprocess";
};

// Keys accepted by applySetting, in sweep-file spelling.
const std::vector<std::string>& sweepKeys();

// One `key = value` setting, in sweep-file spelling ('-' is accepted for '_'). scen_pattern is
// "PATTERN" or "STEM=PATTERN" and accumulates; every other key replaces what it had. Throws
// std::invalid_argument with a message that names neither file nor flag (the caller knows which).
void applySetting(SweepSpec& spec, std::string_view key, std::string_view value);

// Reads `key = value` lines ('#' starts a comment) onto spec. Throws InputError naming the file
// and line. Relative paths in the file are relative to the working directory, like flags.
void loadSweepFile(const std::string& path, SweepSpec& spec);

// "1-25", "5,10,50", "10-100:10", or a mix; throws std::invalid_argument.
std::vector<int> parseIntList(std::string_view text);

std::string fileName(const std::string& path);  // "data/maps/x.map" -> "x.map"
std::string fileStem(const std::string& path);  // "data/maps/x.map" -> "x"

// What identifies a run across sweeps: file names, not paths, so moving the data does not make a
// finished sweep start over.
struct RunKey {
  std::string map;
  std::string scen;
  int agents = 0;
  std::string algo;
  auto operator<=>(const RunKey&) const = default;
};

struct PlannedRun {
  int instance = 0;
  std::string mapPath;
  std::string scenPath;
  int agents = 0;
  std::string algo;
  RunKey key() const { return {fileName(mapPath), fileName(scenPath), agents, algo}; }
};

// Maps, then agents, then instances, then algos, each in the order given; a run identical to an
// earlier one is dropped. Throws std::invalid_argument when a required list is empty.
std::vector<PlannedRun> expandSweep(const SweepSpec& spec);

struct RecordedRuns {
  std::set<RunKey> keys;
  // "LINE: why" for each line that could not be read; such lines are left alone.
  std::vector<std::string> malformed;
  bool endsWithoutNewline = false;  // a torn last line: the next append must start a new line
};

// An absent file is an empty result. Throws std::runtime_error when it exists but cannot be read.
RecordedRuns readRecordedRuns(const std::string& path);

}  // namespace corca::cli

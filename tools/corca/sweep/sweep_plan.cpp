#include "tools/corca/sweep/sweep_plan.h"

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "common/config/params.h"
#include "common/map/input_error.h"
#include "io/input_file.h"

namespace corca::cli {
namespace {

// A typo in a range must not silently plan millions of runs.
constexpr std::size_t kMaxListLength = 100000;

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> splitList(std::string_view text) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  while (true) {
    const auto comma = text.find(',', begin);
    const std::string_view item = trim(text.substr(begin, comma - begin));
    if (item.empty()) throw std::invalid_argument("empty item in list '" + std::string(text) + "'");
    items.emplace_back(item);
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return items;
}

template <typename T>
T parseNumber(std::string_view text, const char* what) {
  text = trim(text);
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw std::invalid_argument("'" + std::string(text) + "' is not " + what);
  return value;
}

double parseSeconds(std::string_view text) {
  const std::string s(trim(text));
  char* end = nullptr;
  const double value = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument("'" + s + "' is not a positive number of seconds");
  return value;
}

std::vector<int> parsePositiveList(std::string_view value, const char* what) {
  std::vector<int> list = parseIntList(value);
  for (int v : list)
    if (v <= 0)
      throw std::invalid_argument(std::string(what) + " must be positive, got " +
                                  std::to_string(v));
  return list;
}

void checkPattern(const std::string& pattern) {
  if (pattern.empty()) throw std::invalid_argument("empty scenario pattern");
  for (std::size_t open = pattern.find('{'); open != std::string::npos;
       open = pattern.find('{', open + 1)) {
    const auto close = pattern.find('}', open);
    const std::string name =
        close == std::string::npos ? "" : pattern.substr(open + 1, close - open - 1);
    if (name != "map" && name != "i")
      throw std::invalid_argument("unknown placeholder in scenario pattern '" + pattern +
                                  "' (only {map} and {i})");
  }
}

std::string substitute(std::string pattern, const std::string& stem, int instance) {
  const std::string number = std::to_string(instance);
  for (const auto& [placeholder, value] :
       {std::pair<std::string, std::string>{"{map}", stem}, {"{i}", number}}) {
    for (auto at = pattern.find(placeholder); at != std::string::npos;
         at = pattern.find(placeholder, at + value.size()))
      pattern.replace(at, placeholder.size(), value);
  }
  return pattern;
}

void setScenPattern(SweepSpec& spec, std::string_view value) {
  const std::string text(trim(value));
  // "STEM=PATTERN" only when what precedes '=' looks like a stem, so a path with '=' still works.
  const auto eq = text.find('=');
  if (eq != std::string::npos && eq > 0 && text.find_first_of("/{", 0) > eq) {
    const std::string stem(trim(std::string_view(text).substr(0, eq)));
    const std::string pattern(trim(std::string_view(text).substr(eq + 1)));
    checkPattern(pattern);
    spec.scenPatternByStem[stem] = pattern;
    return;
  }
  checkPattern(text);
  spec.scenPattern = text;
}

}  // namespace

const std::vector<std::string>& sweepKeys() {
  static const std::vector<std::string> keys = {"maps",       "scen_pattern", "agents",
                                                "instances",  "algos",        "jobs",
                                                "time_limit", "max_steps",    "runtime"};
  return keys;
}

std::vector<int> parseIntList(std::string_view text) {
  std::vector<int> values;
  for (const std::string& item : splitList(text)) {
    const auto dash = item.find('-', 1);
    if (dash == std::string::npos) {
      values.push_back(parseNumber<int>(item, "an integer"));
      continue;
    }
    const auto colon = item.find(':', dash);
    const int first = parseNumber<int>(std::string_view(item).substr(0, dash), "an integer");
    const int last =
        parseNumber<int>(std::string_view(item).substr(
                             dash + 1, colon == std::string::npos ? colon : colon - dash - 1),
                         "an integer");
    const int step = colon == std::string::npos
                         ? 1
                         : parseNumber<int>(std::string_view(item).substr(colon + 1), "an integer");
    if (step <= 0) throw std::invalid_argument("range step must be positive in '" + item + "'");
    if (last < first) throw std::invalid_argument("empty range '" + item + "'");
    if ((static_cast<std::int64_t>(last) - first) / step + values.size() >= kMaxListLength)
      throw std::invalid_argument("range '" + item + "' is too long");
    for (std::int64_t v = first; v <= last; v += step) values.push_back(static_cast<int>(v));
  }
  return values;
}

void applySetting(SweepSpec& spec, std::string_view rawKey, std::string_view value) {
  std::string key(trim(rawKey));
  for (char& c : key)
    if (c == '-') c = '_';
  if (key == "maps") {
    std::vector<std::string> maps = splitList(value);
    for (const std::string& m : maps)
      if (!std::filesystem::is_regular_file(m))
        throw std::invalid_argument("map file not found: " + m);
    spec.maps = std::move(maps);
  } else if (key == "scen_pattern") {
    setScenPattern(spec, value);
  } else if (key == "agents") {
    spec.agents = parsePositiveList(value, "agents");
  } else if (key == "instances") {
    spec.instances = parsePositiveList(value, "instances");
  } else if (key == "algos") {
    std::vector<std::string> algos;
    for (const std::string& name : splitList(value)) {
      const auto algorithm = parseAlgorithm(name);
      if (!algorithm) throw std::invalid_argument("unknown algorithm '" + name + "'");
      // The child reports the canonical name; resuming matches on it.
      algos.emplace_back(algorithmName(*algorithm));
    }
    spec.algos = std::move(algos);
  } else if (key == "jobs") {
    spec.jobs = parseNumber<int>(value, "an integer");
    if (spec.jobs <= 0) throw std::invalid_argument("jobs must be positive");
  } else if (key == "time_limit") {
    spec.timeLimit = parseSeconds(value);
  } else if (key == "max_steps") {
    const auto steps = parseNumber<std::int64_t>(value, "an integer");
    if (steps <= 0 || steps > std::numeric_limits<std::int32_t>::max())
      throw std::invalid_argument("max_steps must be between 1 and 2^31-1");
    spec.maxSteps = steps;
  } else if (key == "runtime") {
    const std::string runtime(trim(value));
    if (runtime != "inprocess" && runtime != "dds")
      throw std::invalid_argument("unknown runtime '" + runtime + "' (inprocess or dds)");
    spec.runtime = runtime;
  } else {
    std::string known;
    for (const std::string& k : sweepKeys()) known += (known.empty() ? "" : ", ") + k;
    throw std::invalid_argument("unknown key '" + key + "' (known: " + known + ")");
  }
}

void loadSweepFile(const std::string& path, SweepSpec& spec) {
  io::checkInputFile(path);
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open sweep file");
  std::map<std::string, int> seen;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::string_view content = line;
    content = trim(content.substr(0, content.find('#')));
    if (content.empty()) continue;
    const auto eq = content.find('=');
    if (eq == std::string_view::npos)
      throw InputError(path, number, "expected 'key = value', got '" + std::string(content) + "'");
    std::string key(trim(content.substr(0, eq)));
    for (char& c : key)
      if (c == '-') c = '_';
    if (key != "scen_pattern") {
      const auto [it, fresh] = seen.emplace(key, number);
      if (!fresh)
        throw InputError(
            path, number,
            "duplicate key '" + key + "' (first on line " + std::to_string(it->second) + ")");
    }
    try {
      applySetting(spec, key, content.substr(eq + 1));
    } catch (const std::invalid_argument& e) {
      throw InputError(path, number, e.what());
    }
  }
  if (in.bad()) throw InputError(path, 0, "read error");
}

std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::string fileStem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

std::vector<PlannedRun> expandSweep(const SweepSpec& spec) {
  if (spec.maps.empty()) throw std::invalid_argument("no maps given (--maps or maps =)");
  if (spec.agents.empty())
    throw std::invalid_argument("no agent counts given (--agents or agents =)");
  if (spec.instances.empty())
    throw std::invalid_argument("no instances given (--instances or instances =)");
  if (spec.algos.empty()) throw std::invalid_argument("no algorithms given (--algos or algos =)");
  std::vector<PlannedRun> runs;
  std::set<RunKey> planned;
  for (const std::string& map : spec.maps) {
    const std::string stem = fileStem(map);
    const auto override = spec.scenPatternByStem.find(stem);
    const std::string& pattern =
        override == spec.scenPatternByStem.end() ? spec.scenPattern : override->second;
    // Without {i} every instance would run the one scenario, and the sweep would record a single
    // run where several were asked for.
    if (spec.instances.size() > 1 && pattern.find("{i}") == std::string::npos)
      throw std::invalid_argument("scenario pattern " + pattern + " has no {i}, but " +
                                  std::to_string(spec.instances.size()) +
                                  " instances were asked for (map " + stem + ")");
    for (int agents : spec.agents) {
      for (int instance : spec.instances) {
        const std::string scen = substitute(pattern, stem, instance);
        // Checked up front: a missing file would otherwise cost one failed run per agent count
        // and algorithm, and the line it leaves would keep a corrected sweep from retrying.
        if (!std::filesystem::is_regular_file(scen))
          throw std::invalid_argument("scenario file not found: " + scen + " (map " + stem +
                                      ", instance " + std::to_string(instance) + ", pattern " +
                                      pattern + ")");
        for (const std::string& algo : spec.algos) {
          PlannedRun run{instance, map, scen, agents, algo};
          if (planned.insert(run.key()).second) runs.push_back(std::move(run));
        }
      }
    }
  }
  return runs;
}

RecordedRuns readRecordedRuns(const std::string& path) {
  RecordedRuns recorded;
  if (!std::filesystem::exists(path)) return recorded;
  io::checkInputFile(path);  // a FIFO or device as --out would be read without end
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    recorded.endsWithoutNewline = in.eof();
    if (trim(line).empty()) continue;
    google::protobuf::Struct object;
    const auto status = google::protobuf::util::JsonStringToMessage(line, &object);
    if (!status.ok()) {
      // Protobuf's message goes on to quote the line over several lines; the first says it.
      const std::string why(status.message());
      recorded.malformed.push_back(std::to_string(number) + ": not a JSON object (" +
                                   why.substr(0, why.find('\n')) + ")");
      continue;
    }
    const auto& fields = object.fields();
    const auto text = [&](const char* name) -> const std::string* {
      const auto it = fields.find(name);
      return it != fields.end() && it->second.has_string_value() ? &it->second.string_value()
                                                                 : nullptr;
    };
    const auto agents = fields.find("agents");
    const std::string* map = text("map");
    const std::string* scen = text("scen");
    const std::string* algo = text("algo");
    if (map == nullptr || scen == nullptr || algo == nullptr || agents == fields.end() ||
        !agents->second.has_number_value() ||
        agents->second.number_value() != std::floor(agents->second.number_value())) {
      recorded.malformed.push_back(std::to_string(number) + ": lacks map, scen, agents or algo");
      continue;
    }
    recorded.keys.insert(
        RunKey{*map, *scen, static_cast<int>(agents->second.number_value()), *algo});
  }
  if (in.bad()) throw std::runtime_error("read error in " + path);
  return recorded;
}

}  // namespace corca::cli

#include "io/map_files.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "common/map/input_error.h"
#include "common/map/movingai.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "proto/scenario.pb.h"

namespace corca::io {
namespace {

// Keeps the first error only: later ones are usually knock-on effects of it.
class FirstErrorCollector : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (has_) return;
    has_ = true;
    line_ = line + 1;  // protobuf counts from 0; -1 (no line) becomes 0, InputError's "none"
    message_ = message + (column >= 0 ? " (column " + std::to_string(column + 1) + ")" : "");
  }

  bool has() const { return has_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  bool has_ = false;
  int line_ = 0;
  std::string message_;
};

Scenario parseScenarioText(const std::string& text, const std::string& path) {
  proto::ScenarioFile file;
  FirstErrorCollector errors;
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, &file)) {
    throw InputError(path, errors.line(),
                     errors.has() ? errors.message() : std::string("malformed scenario"));
  }
  // proto3 cannot tell 0 from absent, and validateInstance compares these with the map, so an
  // omitted field would only surface later as a confusing mismatch.
  if (file.map().empty()) throw InputError(path, 0, "field 'map' is missing or empty");
  if (file.map_width() <= 0 || file.map_height() <= 0) {
    throw InputError(path, 0,
                     "fields 'map_width' and 'map_height' must be positive, got " +
                         std::to_string(file.map_width()) + "x" +
                         std::to_string(file.map_height()));
  }

  Scenario scenario;
  scenario.source = path;
  scenario.mapName = file.map();
  scenario.mapWidth = file.map_width();
  scenario.mapHeight = file.map_height();
  for (int i = 0; i < file.agent_size(); ++i) {
    const proto::Agent& a = file.agent(i);
    // A missing point would silently read as (0, 0), which then fails validation as "outside"
    // or "too close to the border" without saying the field was forgotten.
    if (!a.has_start() || !a.has_goal()) {
      throw InputError(
          path, 0, "agent " + std::to_string(i) + " has no " + (a.has_start() ? "goal" : "start"));
    }
    AgentTask task;
    task.start = Vec2(a.start().x(), a.start().y());
    task.goal = Vec2(a.goal().x(), a.goal().y());
    // Here sourceLine is the 1-based agent number, not a line of the file: messages then read
    // "file:N" for the N-th `agent` block, whatever its layout.
    task.sourceLine = i + 1;
    if (a.has_radius()) task.radius = a.radius();
    if (a.has_max_speed()) task.maxSpeed = a.max_speed();
    scenario.agents.push_back(task);
  }
  return scenario;
}

}  // namespace

Grid loadMapFile(const std::string& path, double cellSize) {
  return parseMovingAiMap(readInputFile(path), path, cellSize);
}

Scenario loadScenarioFile(const std::string& path, double cellSize) {
  if (path.ends_with(".scen")) return parseMovingAiScen(readInputFile(path), path, cellSize);
  if (path.ends_with(".scenario") || path.ends_with(".pbtxt")) {
    return parseScenarioText(readInputFile(path), path);
  }
  throw InputError(path, 0, "unknown scenario format: expected a .scen, .scenario or .pbtxt file");
}

void writeTextFile(const std::string& path, const std::string& text) {
  writeFileAtomically(path, text);
}

}  // namespace corca::io

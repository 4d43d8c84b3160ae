#include "common/robot/pose_log.h"

#include <sstream>

namespace corca::robot {

std::string_view verdictName(PoseVerdict verdict) {
  switch (verdict) {
    case PoseVerdict::kAccepted:
      return "accepted";
    case PoseVerdict::kReanchored:
      return "re-anchored";
    case PoseVerdict::kNotFinite:
      return "not finite";
    case PoseVerdict::kNotNewer:
      return "not newer";
    case PoseVerdict::kJump:
      return "jump";
  }
  return "unknown";
}

std::optional<std::string> poseWarning(std::string_view robot, const PoseOutcome& outcome) {
  std::string line = std::string("robot ").append(robot).append(": ");
  switch (outcome.verdict) {
    case PoseVerdict::kAccepted:
      return std::nullopt;
    case PoseVerdict::kReanchored:
      return line.append("pose re-anchored after a jump (odometry reset), ")
          .append(std::to_string(outcome.count))
          .append(outcome.count == 1 ? " time" : " times");
    case PoseVerdict::kNotFinite:
    case PoseVerdict::kNotNewer:
    case PoseVerdict::kJump:
      if (!outcome.first) return std::nullopt;
      return line.append("pose ignored (")
          .append(verdictName(outcome.verdict))
          .append("); further ones are counted");
  }
  return std::nullopt;
}

std::string poseSummary(std::string_view robot, const PoseFilter& filter) {
  const auto n = [&](PoseVerdict v) { return std::to_string(filter.count(v)); };
  const std::int64_t ignored = filter.count(PoseVerdict::kNotFinite) +
                               filter.count(PoseVerdict::kNotNewer) +
                               filter.count(PoseVerdict::kJump);
  return std::string("robot ")
      .append(robot)
      .append(": ")
      .append(n(PoseVerdict::kAccepted))
      .append(" poses accepted, ")
      .append(std::to_string(ignored))
      .append(" ignored (")
      .append(n(PoseVerdict::kNotFinite))
      .append(" not finite, ")
      .append(n(PoseVerdict::kNotNewer))
      .append(" not newer, ")
      .append(n(PoseVerdict::kJump))
      .append(" jumps), ")
      .append(n(PoseVerdict::kReanchored))
      .append(" re-anchored");
}

std::optional<std::string> BlindWatch::update(std::string_view robot, bool blind,
                                              double blindAfter) {
  if (blind == blind_) return std::nullopt;
  blind_ = blind;
  std::string line = std::string("robot ").append(robot);
  if (blind)
    return line.append(": blind (no usable pose for ")
        .append((std::ostringstream() << blindAfter).str())
        .append(" s): commanding zero");
  return line.append(": sees again");
}

}  // namespace corca::robot

#include "common/robot/ros_names.h"

#include <initializer_list>

namespace corca::robot {
namespace {

// Joins pieces into one string (GCC 12 warns falsely of overlapping copies on "literal" +
// std::string chains).
std::string join(std::initializer_list<std::string_view> pieces) {
  std::string out;
  for (std::string_view piece : pieces) out.append(piece);
  return out;
}

bool isNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// Checks the tokens of `name` (without a leading '/'): says what is wrong, or empty.
std::string tokenError(std::string_view name, bool digitFirst = false) {
  if (name.ends_with('/')) return "ends with '/'";
  bool tokenStart = true;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '/') {
      if (tokenStart) return "has an empty token ('//')";
      tokenStart = true;
      continue;
    }
    if (!isNameChar(c))
      return join(
          {"has '", std::string_view(&c, 1), "' (ROS 2 names allow letters, digits, '_' and '/')"});
    if (tokenStart && !digitFirst && isDigit(c)) return "has a token starting with a digit";
    tokenStart = false;
  }
  return {};
}

}  // namespace

NameResult normaliseNamespace(std::string_view ns) {
  if (ns.empty() || ns == "/") return {"/", {}};
  const std::string_view body = ns.front() == '/' ? ns.substr(1) : ns;
  std::string error = tokenError(body);
  if (!error.empty()) return {{}, join({"namespace '", ns, "' ", error})};
  std::string name = join({"/", body});
  if (name.size() > kMaxNamespaceLength)
    return {{},
            join({"namespace '", name, "' is longer than ", std::to_string(kMaxNamespaceLength),
                  " characters"})};
  return {name, {}};
}

NameResult resolveTopic(std::string_view ns, std::string_view topic) {
  if (topic.empty()) return {{}, "topic name is empty"};
  const bool absolute = topic.front() == '/';
  const std::string_view body = absolute ? topic.substr(1) : topic;
  if (body.empty()) return {{}, "topic name '/' has no name"};
  std::string error = tokenError(body);
  if (!error.empty()) return {{}, join({"topic '", topic, "' ", error})};
  std::string name;
  if (absolute || ns == "/")
    name = join({"/", body});
  else
    name = join({ns, "/", body});
  if (name.size() > kMaxTopicLength)
    return {{},
            join({"topic '", name, "' is longer than ", std::to_string(kMaxTopicLength),
                  " characters"})};
  return {name, {}};
}

std::string ddsTopicName(std::string_view absolute) {
  const std::string_view body = absolute.starts_with('/') ? absolute.substr(1) : absolute;
  return join({"rt/", body});
}

std::optional<std::string> frameIdError(std::string_view frame) {
  if (frame.empty()) return "frame id is empty";
  if (frame.front() == '/')
    return join({"frame id '", frame, "' starts with '/' (tf2 frame ids do not)"});
  std::string error = tokenError(frame, true);
  if (!error.empty()) return join({"frame id '", frame, "' ", error});
  return std::nullopt;
}

std::string robotNamespace(std::string_view pattern, std::int32_t id) {
  std::string ns(pattern);
  const std::string value = std::to_string(id);
  for (auto at = ns.find("{id}"); at != std::string::npos; at = ns.find("{id}", at + value.size()))
    ns.replace(at, 4, value);
  return ns;
}

}  // namespace corca::robot

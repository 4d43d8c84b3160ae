// ROS 2's naming rules for what corca's robot interface is given (issue 21 item 2, "Bad input";
// docs/robot-interface.md "Parameters"): namespaces and topic names as rmw validates them, the
// DDS topic name ROS 2 derives from them ("rt/" + the absolute name), and frame ids.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace corca::robot {

// ROS 2's limit on a fully qualified topic name (255 less 8 kept for the middleware's prefixes)
// and on a namespace (2 fewer, room for "/x").
inline constexpr std::size_t kMaxTopicLength = 247;
inline constexpr std::size_t kMaxNamespaceLength = kMaxTopicLength - 2;

// The namespace in ROS 2's absolute form, or why it is not one. A relative namespace
// ("robot1") is taken as absolute ("/robot1"), as a ROS 2 node takes it; "" and "/" are the
// root. Rules: tokens of letters, digits and '_' separated by single '/', no token starting with
// a digit, no trailing '/', at most kMaxNamespaceLength characters.
struct NameResult {
  std::string name;   // valid when error is empty
  std::string error;  // one line saying what is wrong, empty when valid
  bool ok() const { return error.empty(); }
};
NameResult normaliseNamespace(std::string_view ns);

// The absolute topic name of `topic` in namespace `ns` (already normalised): a relative topic
// ("cmd_vel", "base/cmd_vel") goes under the namespace, an absolute one ("/cmd_vel") stays as
// it is. Same token rules as a namespace; an empty topic is an error.
NameResult resolveTopic(std::string_view ns, std::string_view topic);

// The DDS topic that carries the ROS 2 topic `absolute` ("/robot1/cmd_vel" -> "rt/robot1/cmd_vel").
std::string ddsTopicName(std::string_view absolute);

// Why `frame` is not a usable frame id (tf2's rules: non-empty, no leading '/', and corca asks
// for the characters of a name: letters, digits, '_' and single '/'; a token may start with a
// digit), or nullopt.
std::optional<std::string> frameIdError(std::string_view frame);

// A fleet's namespace pattern for one robot: every "{id}" replaced by its agent id
// ("robot{id}" -> "robot7"). The result is checked like any namespace where it is used.
std::string robotNamespace(std::string_view pattern, std::int32_t id);

}  // namespace corca::robot

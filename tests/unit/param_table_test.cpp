// The parameter table (common/config/param_table.h) against what it stands for: every field of
// Params, every field of config.proto, every run flag, and docs/cli.md's table.
#include "common/config/param_table.h"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <set>
#include <sstream>
#include <type_traits>

#include "io/config_io.h"
#include "io/flags/param_flags.h"

namespace corca {
namespace {

using google::protobuf::FieldDescriptor;

// Params' fields, counted by a structured binding: adding a field breaks this until the binding,
// and so the count the table is checked against, is extended.
constexpr std::size_t kParamsFields = 24;
[[maybe_unused]] void bindEveryField(const Params& p) {
  [[maybe_unused]] const auto& [f1, f2, f3, f4, f5, f6, f7, f8, f9, f10, f11, f12, f13, f14, f15,
                                f16, f17, f18, f19, f20, f21, f22, f23, f24] = p;
}

TEST(ParamTable, HasOneRowPerFieldOfParams) {
  ASSERT_EQ(paramTable().size(), kParamsFields);
  std::set<std::string> names;
  for (const ParamInfo& info : paramTable()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name << " twice";
    for (const ParamInfo& other : paramTable()) {
      if (&other == &info) continue;
      EXPECT_TRUE(info.member != other.member) << info.name << ", " << other.name;
    }
    EXPECT_EQ(std::holds_alternative<std::optional<double> Params::*>(info.member),
              info.unset != nullptr)
        << info.name << ": an optional member needs its unset value, and only one does";
  }
}

FieldDescriptor::CppType protoTypeOf(const ParamMember& member) {
  return std::visit(
      [](auto m) {
        using T = std::decay_t<decltype(Params{}.*m)>;
        if constexpr (std::is_same_v<T, Algorithm> ||
                      std::is_same_v<T, std::optional<TokenProtocol>>)
          return FieldDescriptor::CPPTYPE_STRING;
        if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>)
          return FieldDescriptor::CPPTYPE_DOUBLE;
        if constexpr (std::is_same_v<T, std::uint32_t>) return FieldDescriptor::CPPTYPE_UINT32;
        return FieldDescriptor::CPPTYPE_INT32;
      },
      member);
}

TEST(ParamTable, MatchesConfigProtoFieldForField) {
  const auto* descriptor = proto::Config::descriptor();
  EXPECT_EQ(static_cast<std::size_t>(descriptor->field_count()), paramTable().size());
  for (const ParamInfo& info : paramTable()) {
    const FieldDescriptor* field = descriptor->FindFieldByName(info.name);
    ASSERT_NE(field, nullptr) << "config.proto has no field " << info.name;
    EXPECT_TRUE(field->has_presence()) << info.name << ": unset must be told from zero";
    EXPECT_EQ(field->cpp_type(), protoTypeOf(info.member)) << info.name;
  }
}

// A value of each field other than its default, inside its range and the cross-field rule.
Params everyFieldChanged() {
  Params p;
  for (const ParamInfo& info : paramTable()) {
    std::visit(
        [&](auto m) {
          auto& v = p.*m;
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Algorithm>) {
            v = Algorithm::kCorcaMapf;
          } else if constexpr (std::is_same_v<T, std::optional<TokenProtocol>>) {
            v = TokenProtocol::kHandshake;
          } else if constexpr (std::is_same_v<T, std::optional<double>>) {
            v = 7.0;
          } else if constexpr (std::is_same_v<T, double>) {
            v = v > 0.0 ? 0.5 * v : 0.25;  // halving is exact, so "%g" prints it back
          } else {
            v = v + 1;
          }
        },
        info.member);
  }
  return p;
}

bool sameField(const Params& a, const Params& b, const ParamInfo& info) {
  return std::visit([&](auto m) { return a.*m == b.*m; }, info.member);
}

TEST(ParamTable, EveryFieldSurvivesTheConfigRoundTrip) {
  const Params changed = everyFieldChanged();
  ASSERT_EQ(checkParams(changed), std::nullopt);
  const Params back = io::applyConfig(io::toProto(changed), Params{}, "test");
  for (const ParamInfo& info : paramTable()) {
    EXPECT_FALSE(sameField(changed, Params{}, info)) << info.name << " was not changed";
    EXPECT_TRUE(sameField(changed, back, info)) << info.name;
  }
}

TEST(ParamTable, EveryFieldHasItsFlag) {
  const Params changed = everyFieldChanged();
  std::vector<std::string> args;
  for (const ParamInfo& info : paramTable()) {
    args.push_back(flagName(info));
    args.push_back(valueText(changed, info));
  }
  CLI::App app;
  flags::ParamFlags params;
  params.addTo(app);
  app.parse(std::vector<std::string>(args.rbegin(), args.rend()));
  const Params parsed = params.resolve();
  for (const ParamInfo& info : paramTable()) {
    // The help starts with the meaning, capitalised.
    EXPECT_NE(app.get_option(flagName(info))->get_description().find(info.meaning + 1),
              std::string::npos)
        << flagName(info) << "'s help";
    EXPECT_TRUE(sameField(changed, parsed, info)) << flagName(info);
  }
}

TEST(ParamTable, RangesGiveTheFirstViolationNamingTheField) {
  for (const ParamInfo& info : paramTable()) {
    if (info.range == ParamRange::kAny || info.range == ParamRange::kAlgorithm ||
        info.range == ParamRange::kTokenProtocol)
      continue;
    Params p;
    std::visit(
        [&](auto m) {
          auto& v = p.*m;
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Algorithm> ||
                        std::is_same_v<T, std::optional<TokenProtocol>>) {
          } else if constexpr (std::is_same_v<T, std::optional<double>>) {
            v = -1.0;
          } else {
            v = static_cast<T>(-1);
          }
        },
        info.member);
    const auto problem = checkParams(p);
    ASSERT_TRUE(problem.has_value()) << info.name;
    EXPECT_EQ(problem->substr(0, problem->find(':')), info.name);
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string docsRow(const ParamInfo& info) {
  return "| `" + std::string(info.name) + "` | `" + flagName(info) + "` | " +
         valueText(Params{}, info) + " | " + info.unit + " | " + rangeText(info) + " | " +
         info.meaning + " |";
}

TEST(ParamTable, DocsTableIsTheTable) {
  std::string expected;
  for (const ParamInfo& info : paramTable()) expected += docsRow(info) + "\n";
  const std::string docs = readFile(std::string(CORCA_SOURCE_DIR) + "/docs/cli.md");
  const std::string header = "| config field | flag | default | unit | range | meaning |\n";
  const auto at = docs.find(header);
  ASSERT_NE(at, std::string::npos) << "docs/cli.md has no parameter table; it should read:\n"
                                   << header << expected;
  std::istringstream lines(docs.substr(at + header.size()));
  std::string line, actual;
  std::getline(lines, line);  // the |---| line
  while (std::getline(lines, line) && !line.empty() && line[0] == '|') actual += line + "\n";
  EXPECT_EQ(actual, expected) << "docs/cli.md's parameter table should read:\n" << expected;
}

}  // namespace
}  // namespace corca

#include "common/faults/fault_parse.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

namespace corca::faults {
namespace {

// Strings joined by appending: GCC 12 at -O3 warns falsely (-Wrestrict) on "literal" + string.
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(parts), ...);
  return out;
}

std::string quoted(std::string_view text, std::string_view rest) {
  return cat("'", text, "'", rest);
}

std::vector<std::string_view> split(std::string_view s, char by) {
  std::vector<std::string_view> parts;
  for (;;) {
    const std::size_t at = s.find(by);
    parts.push_back(s.substr(0, at));
    if (at == std::string_view::npos) return parts;
    s.remove_prefix(at + 1);
  }
}

// Reads one token; every failure names it.
class TokenReader {
 public:
  explicit TokenReader(std::string_view token) : token_(token) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw FaultSpecError(std::string(token_), why);
  }

  double number(std::string_view s) const {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
      fail(quoted(s, " is not a number"));
    return v;
  }

  std::int64_t integer(std::string_view s, std::int64_t lo, std::int64_t hi) const {
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
      fail(quoted(s, " is not a whole number"));
    if (v < lo || v > hi)
      fail(cat(std::to_string(v), " is outside [", std::to_string(lo), ", ", std::to_string(hi),
               "]"));
    return v;
  }

  // In seconds; a unit is required, so that 100 is never taken for 100 s by mistake.
  double duration(std::string_view s) const {
    double scale = 1.0;
    if (s.ends_with("ms")) {
      scale = 1e-3;
      s.remove_suffix(2);
    } else if (s.ends_with("s")) {
      s.remove_suffix(1);
    } else {
      fail("a duration needs a unit, ms or s");
    }
    const double v = number(s) * scale;
    if (v < 0.0) fail("a duration must not be negative");
    return v;
  }

  double probability(std::string_view s) const {
    double v = 0.0;
    if (s.ends_with("%")) {
      s.remove_suffix(1);
      v = number(s) / 100.0;
    } else {
      v = number(s);
    }
    if (!(v >= 0.0 && v <= 1.0)) fail("a probability must be within [0, 1] (0% to 100%)");
    return v;
  }

  std::vector<std::string_view> fields(std::string_view value, std::size_t least,
                                       std::size_t most) const {
    std::vector<std::string_view> f = split(value, '/');
    if (f.size() < least || f.size() > most)
      fail(cat("expects ", std::to_string(least),
               least == most ? std::string() : cat(" to ", std::to_string(most)),
               " values joined by '/'"));
    return f;
  }

  std::vector<std::int32_t> agents(std::string_view s) const {
    std::vector<std::int32_t> ids;
    constexpr std::int64_t kMax = std::numeric_limits<std::int32_t>::max();
    for (std::string_view range : split(s, '+')) {
      const std::size_t dash = range.find('-');
      const std::int64_t lo = integer(range.substr(0, dash), 0, kMax);
      const std::int64_t hi =
          dash == std::string_view::npos ? lo : integer(range.substr(dash + 1), lo, kMax);
      if (hi - lo > 1'000'000) fail("an agent range of over a million agents");
      for (std::int64_t id = lo; id <= hi; ++id) ids.push_back(static_cast<std::int32_t>(id));
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
  }

 private:
  std::string_view token_;
};

void readToken(std::string_view token, FaultSpec& spec) {
  const TokenReader r(token);
  std::string_view body = token;
  LinkFaults* link = &spec.all;
  const std::size_t colon = body.find(':');
  if (colon != std::string_view::npos) {
    const std::string_view prefix = body.substr(0, colon);
    const std::size_t arrow = prefix.find('>');
    if (arrow == std::string_view::npos) r.fail("a link prefix is written SENDER>RECEIVER:");
    constexpr std::int64_t kMax = std::numeric_limits<std::int32_t>::max();
    const auto from = static_cast<std::int32_t>(r.integer(prefix.substr(0, arrow), 0, kMax));
    const auto to = static_cast<std::int32_t>(r.integer(prefix.substr(arrow + 1), 0, kMax));
    const auto [at, added] = spec.links.try_emplace({from, to}, spec.all);
    link = &at->second;
    body.remove_prefix(colon + 1);
  }
  const std::size_t eq = body.find('=');
  if (eq == std::string_view::npos) r.fail("expected key=value");
  const std::string_view key = body.substr(0, eq);
  const std::string_view value = body.substr(eq + 1);
  const bool global = link == &spec.all;
  if (key == "latency") {
    link->latency.fixedS = r.duration(value);
  } else if (key == "jitter") {
    link->latency.jitterS = r.duration(value);
  } else if (key == "tail") {
    const auto f = r.fields(value, 1, 2);
    link->latency.tailScaleS = r.duration(f[0]);
    link->latency.tailShape = f.size() > 1 ? r.number(f[1]) : 2.0;
    if (!(link->latency.tailShape > 0.0)) r.fail("a tail's shape must be positive");
  } else if (key == "loss") {
    link->loss.p = r.probability(value);
  } else if (key == "burst") {
    const auto f = r.fields(value, 2, 3);
    link->loss.goodToBad = r.probability(f[0]);
    link->loss.badToGood = r.probability(f[1]);
    link->loss.lossInBad = f.size() > 2 ? r.probability(f[2]) : 1.0;
    if (link->loss.goodToBad > 0.0 && link->loss.badToGood == 0.0)
      r.fail("a burst that never ends (bad->good is 0) is a partition; write one");
  } else if (key == "dup") {
    link->duplicate = r.probability(value);
  } else if (key == "reorder") {
    const auto f = r.fields(value, 2, 2);
    link->reorder = r.probability(f[0]);
    link->reorderS = r.duration(f[1]);
  } else if (key == "partition" && global) {
    const auto f = r.fields(value, 2, 2);
    const std::size_t dash = f[0].find('-');
    if (dash == std::string_view::npos) r.fail("a partition's interval is written START-END");
    Partition p;
    p.startS = r.duration(f[0].substr(0, dash));
    p.endS = r.duration(f[0].substr(dash + 1));
    if (!(p.endS > p.startS)) r.fail("a partition must end after it starts");
    p.side = r.agents(f[1]);
    spec.partitions.push_back(std::move(p));
  } else if (key == "seed" && global) {
    spec.seed =
        static_cast<std::uint64_t>(r.integer(value, 0, std::numeric_limits<std::int64_t>::max()));
  } else if (key == "partition" || key == "seed") {
    r.fail(quoted(key, " applies to every link, not to one"));
  } else {
    r.fail(cat("unknown key ", quoted(key,
                                      " (latency, jitter, tail, loss, burst, dup, reorder, "
                                      "partition, seed)")));
  }
}

std::string num(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

std::string agentList(const std::vector<std::int32_t>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    if (!out.empty()) out += '+';
    out += std::to_string(ids[i]);
    if (j > i) out.append("-").append(std::to_string(ids[j]));
    i = j + 1;
  }
  return out;
}

void describeLink(const LinkFaults& f, const LinkFaults& none, const std::string& prefix,
                  std::vector<std::string>& out) {
  if (f.latency.fixedS != none.latency.fixedS)
    out.push_back(cat(prefix, "latency=", num(f.latency.fixedS), "s"));
  if (f.latency.jitterS != none.latency.jitterS)
    out.push_back(cat(prefix, "jitter=", num(f.latency.jitterS), "s"));
  if (f.latency.tailScaleS != none.latency.tailScaleS ||
      f.latency.tailShape != none.latency.tailShape)
    out.push_back(cat(prefix, "tail=", num(f.latency.tailScaleS), "s/", num(f.latency.tailShape)));
  if (f.loss.p != none.loss.p) out.push_back(cat(prefix, "loss=", num(f.loss.p)));
  if (f.loss.goodToBad != none.loss.goodToBad || f.loss.badToGood != none.loss.badToGood ||
      f.loss.lossInBad != none.loss.lossInBad)
    out.push_back(cat(prefix, "burst=", num(f.loss.goodToBad), "/", num(f.loss.badToGood), "/",
                      num(f.loss.lossInBad)));
  if (f.duplicate != none.duplicate) out.push_back(cat(prefix, "dup=", num(f.duplicate)));
  if (f.reorder != none.reorder || f.reorderS != none.reorderS)
    out.push_back(cat(prefix, "reorder=", num(f.reorder), "/", num(f.reorderS), "s"));
}

}  // namespace

FaultSpec parseFaultSpec(std::string_view text) {
  FaultSpec spec;
  if (text == "none") return spec;
  if (text.empty()) throw FaultSpecError("", "an empty fault spec (write 'none' for no faults)");
  std::vector<std::string_view> linkTokens;
  for (std::string_view token : split(text, ',')) {
    if (token.empty()) throw FaultSpecError("", "an empty token (two commas, or one at an end)");
    // A link takes the global faults, wherever they are written, and overrides what it names.
    if (token.substr(0, token.find('=')).find(':') != std::string_view::npos)
      linkTokens.push_back(token);
    else
      readToken(token, spec);
  }
  for (std::string_view token : linkTokens) readToken(token, spec);
  std::erase_if(spec.links, [&](const auto& l) { return l.second == spec.all; });
  return spec;
}

std::string describe(const FaultSpec& spec) {
  std::vector<std::string> tokens;
  if (spec.seed != FaultSpec{}.seed) tokens.push_back(cat("seed=", std::to_string(spec.seed)));
  describeLink(spec.all, LinkFaults{}, "", tokens);
  for (const auto& [link, f] : spec.links)
    describeLink(f, spec.all,
                 cat(std::to_string(link.first), ">", std::to_string(link.second), ":"), tokens);
  for (const Partition& p : spec.partitions)
    tokens.push_back(cat("partition=", num(p.startS), "s-", num(p.endS), "s/", agentList(p.side)));
  if (tokens.empty()) return "none";
  std::string out;
  for (const std::string& t : tokens) out += (out.empty() ? "" : ",") + t;
  return out;
}

}  // namespace corca::faults

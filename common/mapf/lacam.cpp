#include "common/mapf/lacam.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "common/mapf/pibt.h"
#include "common/random/splitmix64.h"

namespace corca::mapf {
namespace {

// PIBT calls allowed per node of the budget, failed and duplicate ones included, so that a
// search stuck among known configurations stops as surely as one that keeps finding new ones.
constexpr std::int64_t kCallsPerNode = 8;

// A node of a constraint tree: "agent `who` goes to `where`", plus everything its ancestors fix.
struct LowNode {
  int parent;
  int who;
  int where;
  int depth;
};

struct HighNode {
  std::vector<int> config;
  std::vector<int> order;       // agents by decreasing priority
  std::vector<float> priority;  // PIBT's dynamic priorities; float halves their memory
  int parent = -1;
  int sameHash = -1;      // next node whose configuration has the same hash
  std::vector<int> tree;  // low-level nodes still to try, breadth-first from `head`
  std::size_t head = 0;
};

std::uint64_t hashConfig(const std::vector<int>& config) {
  std::uint64_t h = 0x243f6a8885a308d3ULL;
  for (int v : config) {
    h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) + 0x9e3779b97f4a7c15ULL +
         (h << 6) + (h >> 2);
  }
  return h;
}

class Search {
 public:
  Search(const MapfGraph& graph, const DistanceTables& dist, const std::vector<int>& goals,
         std::uint64_t seed)
      : graph_(graph), dist_(dist), goals_(goals), pibt_(graph, dist), rng_(seed) {}

  LacamResult run(const std::vector<int>& starts, std::int64_t maxNodes);

 private:
  int addNode(std::vector<int> config, int parent);
  int find(const std::vector<int>& config) const;
  void expandLowNode(HighNode& node, int low);
  void collectConstraints(int low);
  LacamResult solution(int goalNode) const;

  const MapfGraph& graph_;
  const DistanceTables& dist_;
  const std::vector<int>& goals_;
  Pibt pibt_;
  SplitMix64 rng_;
  std::vector<HighNode> nodes_;
  std::vector<LowNode> lowNodes_;
  // Hash -> newest node with that hash, older ones chained by sameHash; only looked up.
  std::unordered_map<std::uint64_t, int> explored_;
  std::vector<StepConstraint> constraints_;
  std::vector<int> candidates_;
};

int Search::addNode(std::vector<int> config, int parent) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  HighNode& node = nodes_.back();
  const std::size_t n = config.size();
  node.priority.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int d = dist_.dist(static_cast<int>(i), config[i]);
    if (parent == -1) {
      // Farther agents first, as in PIBT; the random half only breaks ties.
      const double spread = static_cast<double>(d) / static_cast<double>(graph_.cellCount() + 1);
      node.priority[i] = static_cast<float>(0.5 * spread + 0.5 * rng_.unit());
    } else {
      // An agent that has not arrived gains priority each step; arrival resets it to the
      // tie-breaking fraction, so agents still travelling go first.
      const float old = nodes_[static_cast<std::size_t>(parent)].priority[i];
      node.priority[i] = d != 0 ? old + 1.0F : old - static_cast<float>(static_cast<int>(old));
    }
  }
  node.order.resize(n);
  std::iota(node.order.begin(), node.order.end(), 0);
  std::stable_sort(node.order.begin(), node.order.end(),
                   [&node](int a, int b) { return node.priority[a] > node.priority[b]; });
  node.config = std::move(config);
  node.parent = parent;
  lowNodes_.push_back({-1, -1, -1, 0});
  node.tree.push_back(static_cast<int>(lowNodes_.size()) - 1);

  const auto [it, inserted] = explored_.emplace(hashConfig(node.config), id);
  if (!inserted) {
    node.sameHash = it->second;
    it->second = id;
  }
  return id;
}

int Search::find(const std::vector<int>& config) const {
  const auto it = explored_.find(hashConfig(config));
  if (it == explored_.end()) return -1;
  for (int id = it->second; id != -1; id = nodes_[static_cast<std::size_t>(id)].sameHash) {
    if (nodes_[static_cast<std::size_t>(id)].config == config) return id;
  }
  return -1;
}

void Search::expandLowNode(HighNode& node, int low) {
  const LowNode parent = lowNodes_[static_cast<std::size_t>(low)];
  if (parent.depth >= static_cast<int>(node.config.size())) return;
  const int agent = node.order[static_cast<std::size_t>(parent.depth)];
  const int here = node.config[static_cast<std::size_t>(agent)];
  candidates_.assign(graph_.neighbours(here).begin(), graph_.neighbours(here).end());
  candidates_.push_back(here);
  rng_.shuffle(candidates_);
  for (int v : candidates_) {
    lowNodes_.push_back({low, agent, v, parent.depth + 1});
    node.tree.push_back(static_cast<int>(lowNodes_.size()) - 1);
  }
}

void Search::collectConstraints(int low) {
  constraints_.clear();
  for (int k = low; lowNodes_[static_cast<std::size_t>(k)].parent != -1;
       k = lowNodes_[static_cast<std::size_t>(k)].parent) {
    constraints_.emplace_back(lowNodes_[static_cast<std::size_t>(k)].who,
                              lowNodes_[static_cast<std::size_t>(k)].where);
  }
  // Root-first, the order in which the tree added them.
  std::reverse(constraints_.begin(), constraints_.end());
}

LacamResult Search::run(const std::vector<int>& starts, std::int64_t maxNodes) {
  LacamResult result;
  const int root = addNode(starts, -1);
  if (starts == goals_) return solution(root);
  std::vector<int> open{root};
  std::vector<int> next;
  std::int64_t calls = 0;
  const std::int64_t maxCalls = maxNodes > std::numeric_limits<std::int64_t>::max() / kCallsPerNode
                                    ? std::numeric_limits<std::int64_t>::max()
                                    : kCallsPerNode * maxNodes;
  while (!open.empty()) {
    const int id = open.back();
    HighNode& node = nodes_[static_cast<std::size_t>(id)];
    if (node.head == node.tree.size()) {
      open.pop_back();
      continue;
    }
    if (calls >= maxCalls) break;
    ++calls;
    const int low = node.tree[node.head++];
    expandLowNode(node, low);
    collectConstraints(low);
    if (!pibt_.generate(node.config, node.order, constraints_, rng_, next)) continue;
    const int known = find(next);
    if (known != -1) {
      // As in LaCAM*: revisiting a known configuration resumes the search from it, which
      // escapes dead ends sooner than carrying on below the current node.
      open.push_back(known);
      continue;
    }
    if (static_cast<std::int64_t>(nodes_.size()) >= maxNodes) break;
    const int child = addNode(next, id);  // invalidates `node`
    if (nodes_[static_cast<std::size_t>(child)].config == goals_) return solution(child);
    open.push_back(child);
  }
  result.exhausted = open.empty();
  result.nodes = static_cast<std::int64_t>(nodes_.size());
  return result;
}

LacamResult Search::solution(int goalNode) const {
  LacamResult result;
  result.solved = true;
  result.nodes = static_cast<std::int64_t>(nodes_.size());
  for (int id = goalNode; id != -1; id = nodes_[static_cast<std::size_t>(id)].parent) {
    result.configs.push_back(nodes_[static_cast<std::size_t>(id)].config);
  }
  std::reverse(result.configs.begin(), result.configs.end());
  return result;
}

}  // namespace

LacamResult solveLacam(const MapfGraph& graph, const DistanceTables& dist,
                       const std::vector<int>& starts, const std::vector<int>& goals,
                       std::int64_t maxNodes, std::uint64_t seed) {
  Search search(graph, dist, goals, seed);
  return search.run(starts, std::max<std::int64_t>(maxNodes, 1));
}

}  // namespace corca::mapf

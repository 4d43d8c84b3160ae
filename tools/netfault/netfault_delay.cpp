// corca-netfault-delay: latency in the kernel's path for hosts as network namespaces (issue 22,
// item 2, "In the kernel"; deploy/testbed/netfault.sh, docs/deploy.md "Faults in the kernel").
// This kernel has no netem, but it queues packets to userspace (NFQUEUE): a rule sends the
// packets to fault to queue N, this program takes each one's id, holds it for the latency (plus a
// uniform jitter, seeded) and then gives the kernel its verdict, accept, which lets the packet go
// on where it was stopped. The packet itself never leaves the kernel (metadata-only copies).
// SIGINT or SIGTERM lets every held packet go at once and ends the program, printing what it did.

// glibc's netinet/in.h before the kernel's linux/in.h (under linux/netfilter.h), which then
// leaves glibc's definitions alone; the other way round they collide.
// clang-format off
#include <netinet/in.h>
#include <linux/netfilter.h>
// clang-format on
#include <libnetfilter_queue/libnetfilter_queue.h>
#include <poll.h>
#include <sys/socket.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <queue>
#include <random>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct Held {
  Clock::time_point due;
  std::uint64_t order;  // arrival order: equal due times leave in the order they came
  std::uint32_t id;
  bool operator>(const Held& o) const { return due != o.due ? due > o.due : order > o.order; }
};

struct Delayer {
  Clock::duration latency{};
  double jitterMs = 0.0;
  std::mt19937_64 random;
  std::priority_queue<Held, std::vector<Held>, std::greater<>> held;
  std::uint64_t arrived = 0;
  std::size_t mostHeld = 0;

  Clock::duration delay() {
    if (jitterMs <= 0.0) return latency;
    const double ms = std::uniform_real_distribution<double>(-jitterMs, jitterMs)(random);
    return std::max(Clock::duration::zero(),
                    latency + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double, std::milli>(ms)));
  }
};

volatile std::sig_atomic_t stopping = 0;
void onSignal(int) {
  stopping = 1;
}

int onPacket(nfq_q_handle*, nfgenmsg*, nfq_data* packet, void* data) {
  auto& d = *static_cast<Delayer*>(data);
  const nfqnl_msg_packet_hdr* header = nfq_get_msg_packet_hdr(packet);
  if (!header) return 0;
  d.held.push({Clock::now() + d.delay(), d.arrived++, ntohl(header->packet_id)});
  d.mostHeld = std::max(d.mostHeld, d.held.size());
  return 0;
}

int fail(const char* what) {
  std::fprintf(stderr, "corca-netfault-delay: error: %s: %s\n", what, std::strerror(errno));
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Holds the packets of an NFQUEUE queue for a latency, then accepts them"};
  int queueNum = 0;
  double latencyMs = 0.0;
  double jitterMs = 0.0;
  std::uint64_t seed = 1;
  std::uint32_t maxHeld = 65536;
  app.add_option("--queue", queueNum, "The NFQUEUE queue number (iptables -j NFQUEUE --queue-num)")
      ->required()
      ->check(CLI::Range(0, 65535));
  app.add_option("--latency-ms", latencyMs, "Each packet's delay")
      ->required()
      ->check(CLI::Range(0.0, 60000.0));
  app.add_option("--jitter-ms", jitterMs, "Plus a uniform draw in [-J, J] (reorders packets)")
      ->check(CLI::Range(0.0, 60000.0));
  app.add_option("--seed", seed, "Seed of the jitter's draws");
  app.add_option("--max-held", maxHeld, "Packets the kernel may hold; past that it drops them")
      ->check(CLI::Range(1u, 1u << 24));
  CLI11_PARSE(app, argc, argv);

  Delayer d;
  d.latency = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double, std::milli>(latencyMs));
  d.jitterMs = jitterMs;
  d.random.seed(seed);

  nfq_handle* handle = nfq_open();
  if (!handle) return fail("nfq_open (is CONFIG_NETFILTER_NETLINK_QUEUE in the kernel?)");
  nfq_q_handle* queue =
      nfq_create_queue(handle, static_cast<std::uint16_t>(queueNum), onPacket, &d);
  if (!queue) return fail("nfq_create_queue (is another program bound to this queue?)");
  if (nfq_set_mode(queue, NFQNL_COPY_META, 0) < 0) return fail("nfq_set_mode");
  if (nfq_set_queue_maxlen(queue, maxHeld) < 0) return fail("nfq_set_queue_maxlen");
  // Room for a burst of notes: a note lost to a full socket would leave its packet held for good.
  nfnl_rcvbufsiz(nfq_nfnlh(handle), 16u << 20);

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  const int fd = nfq_fd(handle);
  std::vector<char> buffer(1 << 16);
  std::uint64_t released = 0, overruns = 0;
  const auto release = [&](bool all) {
    const auto now = Clock::now();
    while (!d.held.empty() && (all || d.held.top().due <= now)) {
      nfq_set_verdict(queue, d.held.top().id, NF_ACCEPT, 0, nullptr);
      d.held.pop();
      ++released;
    }
  };
  std::fprintf(stderr, "corca-netfault-delay: queue %d: holding packets %.3g ms (+- %.3g ms)\n",
               queueNum, latencyMs, jitterMs);
  while (!stopping) {
    int timeoutMs = 100;
    if (!d.held.empty()) {
      const auto wait = d.held.top().due - Clock::now();
      timeoutMs = static_cast<int>(std::clamp<std::int64_t>(
          std::chrono::ceil<std::chrono::milliseconds>(wait).count(), 0, 100));
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeoutMs) > 0) {
      const ssize_t n = ::recv(fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
      if (n > 0)
        nfq_handle_packet(handle, buffer.data(), static_cast<int>(n));
      else if (n < 0 && errno == ENOBUFS)
        ++overruns;
    }
    release(false);
  }
  release(true);
  nfq_destroy_queue(queue);
  nfq_close(handle);
  std::fprintf(stderr,
               "corca-netfault-delay: queue %d: %llu packets delayed, at most %zu held at once, "
               "%llu socket overruns\n",
               queueNum, static_cast<unsigned long long>(released), d.mostHeld,
               static_cast<unsigned long long>(overruns));
  return 0;
}

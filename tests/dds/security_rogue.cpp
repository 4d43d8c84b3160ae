// A rogue DDS process for tests/dds_integration/security_test.cpp (issue 24 item 5): it holds a
// real certificate of a fleet (an agent block's) and tries what that certificate must not allow.
//   --tick          publish a tick, the sim host's topic: the permissions refuse the writer
//   --claim F-L     announce itself as the host of agents F-L (not its block) and send their
//                   bundles, in its own block's partition, which its permissions allow: the
//                   readers refuse them, since its GUID is not that of block F-L's certificate
//                   (two a second: a flood of the block's key would push the real bundles out
//                   of the readers' history, a denial of service no permission prevents,
//                   docs/security.md)
//   --hostile       (no certificate needed) for every tick of a run, send every agent process
//                   bundles of that step it must not use: one from a block the run does not
//                   have, and one under each other block's key whose states are not finite,
//                   off the map, teleported or of agents outside the block (issue 24, item 3)
// Prints what happened; exit 0 when it published, 5 when it was refused.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <iostream>
#include <limits>
#include <thread>

#include "dds/participant.h"
#include "idl/corca_messages.h"

namespace {

namespace dds = corca::dds;
namespace idl = corca::idl;
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
constexpr int kRefused = 5;

int publishTick(dds::Participant& participant) {
  try {
    auto* writer = participant.writer(dds::TopicKind::kTick);
    idl::Tick tick;
    tick.step(0);
    writer->write(&tick);
    std::cout << "rogue: published a tick\n";
    return 0;
  } catch (const std::exception& e) {
    std::cout << "rogue: refused: " << e.what() << "\n";
    return kRefused;
  }
}

int claimBlock(dds::Participant& participant, std::int32_t first, std::int32_t count,
               double seconds) {
  auto* ready = participant.writer(dds::TopicKind::kReady);
  auto* states = participant.writer(dds::TopicKind::kStates);
  idl::Ready note;
  note.first_agent(first);
  note.agent_count(count);
  note.run_id("rogue");
  note.pid(static_cast<std::int32_t>(getpid()));
  ready->write(&note);
  std::cout << "rogue: sent the ready note" << std::endl;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (std::int64_t step = 0; std::chrono::steady_clock::now() < end; ++step) {
    idl::StateBundle bundle;
    bundle.first_agent(first);
    bundle.step(step);
    states->write(&bundle);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  std::cout << "rogue: announced agents " << first << "-" << first + count - 1 << "\n";
  return 0;
}

idl::AgentState hostileState(std::int32_t id, std::int64_t step, double x, double y) {
  idl::AgentState s;
  s.id(id);
  s.step(step);
  s.position_x(x);
  s.position_y(y);
  return s;
}

int sendHostileBundles(dds::Participant& participant, double seconds) {
  dds::Wakeup wakeup;
  auto* ticks = participant.reader(dds::TopicKind::kTick, wakeup);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::int64_t sent = 0;
  std::uint64_t seen = 0;
  while (std::chrono::steady_clock::now() < end) {
    idl::Tick tick;
    fdds::SampleInfo info;
    bool stop = false;
    while (ticks->take_next_sample(&tick, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (tick.stop()) stop = true;
      const auto& firsts = tick.process_first();
      const auto& counts = tick.process_count();
      const double nan = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t to = 0; to < firsts.size(); ++to) {
        auto* inbox = participant.inboxWriter(firsts[to]);
        idl::StateBundle stranger;
        stranger.first_agent(100000);
        stranger.step(tick.step());
        stranger.states().push_back(hostileState(firsts[to], tick.step(), 1.0, 1.0));
        inbox->write(&stranger);
        for (std::size_t from = 0; from < firsts.size(); ++from) {
          if (from == to) continue;
          const std::int32_t first = firsts[from];
          idl::StateBundle forged;
          forged.first_agent(first);
          forged.step(tick.step());
          forged.states().push_back(hostileState(first, tick.step(), nan, 2.0));
          forged.states().push_back(hostileState(first, tick.step(), -50.0, 2.0));
          forged.states().push_back(hostileState(first, tick.step(), 1e6, 1e6));
          forged.states().push_back(hostileState(first + counts[from], tick.step(), 2.0, 2.0));
          inbox->write(&forged);
          ++sent;
        }
      }
    }
    if (stop) break;
    seen = wakeup.waitAfter(seen, std::chrono::milliseconds(20));
  }
  std::cout << "rogue: sent " << sent << " hostile bundles\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"corca_security_rogue: what a stolen agent certificate must not be able to do"};
  corca::dds::BusOptions bus;
  std::string claim;
  bool tick = false;
  double seconds = 3.0;
  bool hostile = false;
  app.add_option("--security", bus.security, "The certificate's folder");
  app.add_flag("--hostile", hostile, "Send every process bundles it must not use, every step");
  app.add_option("--domain", bus.domain)->required();
  app.add_option("--claim", claim, "F-L: the block to pose as");
  app.add_flag("--tick", tick, "Publish a tick");
  app.add_option("--seconds", seconds, "How long to keep sending the claimed block's bundles");
  CLI11_PARSE(app, argc, argv);
  bus.name = "corca-rogue";
  try {
    corca::dds::Participant participant(bus);
    if (tick) return publishTick(participant);
    if (hostile) return sendHostileBundles(participant, seconds);
    const auto dash = claim.find('-');
    if (dash == std::string::npos) throw std::invalid_argument("--claim F-L or --tick");
    const std::int32_t first = std::stoi(claim.substr(0, dash));
    const std::int32_t last = std::stoi(claim.substr(dash + 1));
    return claimBlock(participant, first, last - first + 1, seconds);
  } catch (const std::exception& e) {
    std::cerr << "rogue: error: " << e.what() << "\n";
    return 4;
  }
}

// A rogue DDS process for tests/dds_integration/security_test.cpp (issue 24 item 5): it holds a
// real certificate of a fleet (an agent block's) and tries what that certificate must not allow.
//   --tick          publish a tick, the sim host's topic: the permissions refuse the writer
//   --claim F-L     announce itself as the host of agents F-L (not its block) and send their
//                   bundles, in its own block's partition, which its permissions allow: the
//                   readers refuse them, since its GUID is not that of block F-L's certificate
//                   (two a second: a flood of the block's key would push the real bundles out
//                   of the readers' history, a denial of service no permission prevents,
//                   docs/security.md)
// Prints what happened; exit 0 when it published, 5 when it was refused.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <thread>

#include "dds/participant.h"
#include "idl/corca_messages.h"

namespace {

namespace dds = corca::dds;
namespace idl = corca::idl;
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"corca_security_rogue: what a stolen agent certificate must not be able to do"};
  corca::dds::BusOptions bus;
  std::string claim;
  bool tick = false;
  double seconds = 3.0;
  app.add_option("--security", bus.security, "The certificate's folder")->required();
  app.add_option("--domain", bus.domain)->required();
  app.add_option("--claim", claim, "F-L: the block to pose as");
  app.add_flag("--tick", tick, "Publish a tick");
  app.add_option("--seconds", seconds, "How long to keep sending the claimed block's bundles");
  CLI11_PARSE(app, argc, argv);
  bus.name = "corca-rogue";
  try {
    corca::dds::Participant participant(bus);
    if (tick) return publishTick(participant);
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

// Network faults in wall-clock time (issue 22 item 2, "In wall-clock time, inside the DDS
// transport"; docs/resilience.md): a Fast DDS ChainingTransport over UDPv4, installed in a
// wall-clock agent process's participant under `--fault`, that delays, drops and duplicates what
// other agent processes send this one. It faults on receive: a datagram is recognised as
// agent-to-agent by the GUID prefix of its RTPS header (the sender's participant, mapped to the
// agent process it hosts by the world's ticks) and by naming only user endpoints (discovery and
// liveliness stay whole); its fate comes from common/faults/datagram_fates.h; a delayed copy
// waits in a queue that a timer thread delivers when due, so that no Fast DDS thread ever
// sleeps. The world, the coordinator, the robot's link to its base and discovery are not faulted.
#pragma once

#include <chrono>
#include <cstdint>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/faults/datagram_fates.h"
#include "common/membership/peer.h"
#include "dds/bus_options.h"

namespace corca::dds {

// What a wall-clock agent process and its fault transport share (the transport runs on Fast
// DDS's threads, the agent on its own): the fates, who hosts which agents, and the run's clock.
class FaultLinks {
 public:
  // `self`: the first agent of this process, the receiver of every link it faults.
  FaultLinks(faults::FaultSpec spec, std::int32_t self);

  // The run's agent processes, as a tick lists them: first agent and participant prefix (12
  // bytes each). A process is named by its first agent: with one robot per process, its agent.
  void setProcesses(const std::vector<std::int32_t>& first,
                    const std::vector<std::uint8_t>& prefixes);
  // Cycle 0 on the steady clock, and run time per wall time: the fault spec's durations are run
  // time (a delay d holds a datagram d / speed of wall time), and so are its partitions' times.
  void setClock(std::chrono::steady_clock::time_point cycle0, double speed);

  // The fate of a datagram of user traffic from the participant `sender` received now; none when
  // the sender is not another agent process of the run (or the run has not started).
  struct Verdict {
    faults::Fate fate;
    double speed = 1.0;
  };
  std::optional<Verdict> judge(const membership::PeerId& sender);

  faults::FaultTally tally() const;
  // One line for the log: datagrams faulted, lost, duplicated, and the mean delay.
  std::string summary() const;

 private:
  mutable std::mutex mutex_;
  faults::DatagramFates fates_;
  std::int32_t self_;
  std::map<membership::PeerId, std::int32_t> processes_;  // participant -> first agent
  std::optional<std::chrono::steady_clock::time_point> cycle0_;
  double speed_ = 1.0;
};

// Shared state for `--fault SPEC` on a wall-clock agent hosting agents from `first`; null for a
// spec without faults (the participant then keeps the plain UDP transport).
std::shared_ptr<FaultLinks> faultLinksFor(const faults::FaultSpec& spec, std::int32_t first);

// dds/participant.cpp's hook: wraps the UDPv4 transport of `qos` in the fault transport of
// `options.faults`. Throws std::invalid_argument for a transport other than udp (shared memory
// and a profile's transports would bypass it).
void installFaultTransport(eprosima::fastdds::dds::DomainParticipantQos& qos,
                           const BusOptions& options);

}  // namespace corca::dds

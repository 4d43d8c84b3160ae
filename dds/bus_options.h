// How a process joins the DDS bus. Plain values, without Fast DDS, so that every process (and
// `corca launch`, which passes them on) can parse them without compiling all of Fast DDS.
#pragma once

#include <memory>
#include <string>

namespace corca::dds {

class FaultLinks;  // dds/fault_transport.h

struct BusOptions {
  int domain = 0;
  std::string transport = "udp";  // udp (127.0.0.1 only), shm, or profile (Fast DDS XML default)
  std::string profileFile;        // for transport "profile": the XML file to load
  double leaseSeconds = 2.0;      // peers give this process up after this long without news
  std::string name = "corca";
  // DDS-Security (docs/security.md): the process's folder from `corca keys` (empty: off), and the
  // partition its writers publish in (an agent's block; empty: its certificate's role's).
  std::string security;
  std::string securityPartition;
  // A wall-clock agent under --fault: its UDP transport faults what other agent processes send
  // it (dds/fault_transport.h). Null: the network as it is.
  std::shared_ptr<FaultLinks> faults;
};

}  // namespace corca::dds

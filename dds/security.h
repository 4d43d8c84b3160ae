// DDS-Security on a participant (issue 24 item 5, docs/security.md): with `--security DIR` the
// participant loads Fast DDS's builtin plugins (authentication PKI-DH, access control
// Permissions, cryptography AES-GCM-GMAC) with the files of DIR, its writers publish in the
// partition its grant allows, and its readers check that a sample speaks for the block whose
// certificate its sender holds.
#pragma once

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

#include <array>
#include <cstdint>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "dds/bus_options.h"
#include "dds/security_names.h"

namespace corca::dds {

// The common name of the certificate DIR/cert.pem ("corca-agent-0-3"); throws
// security::SecurityFileError.
std::string certificateName(const std::string& dir);

// Nothing when options.security is empty; else the plugins' properties on `qos`.
void applySecurity(eprosima::fastdds::dds::DomainParticipantQos& qos, const BusOptions& options);
// The partition this process's writers publish in (options.securityPartition, else the one of
// its certificate's role), and every partition for its readers. Nothing without security.
void applySecurity(eprosima::fastdds::dds::PublisherQos& qos, const BusOptions& options);
void applySecurity(eprosima::fastdds::dds::SubscriberQos& qos, const BusOptions& options);

// A peer authenticated (logged at info) or refused (a warning naming its GUID).
void logAuthentication(const eprosima::fastrtps::rtps::ParticipantAuthenticationInfo& info);

// Why an endpoint may have been refused: "" without security, else the grant that did not
// allow it (Fast DDS's access control says no more than a null endpoint).
std::string securityRefusal(const BusOptions& options);

// Whether a sample that speaks for agents first..first+count-1 (first -1: the sim host) came
// from a participant holding that block's certificate: PKI-DH derives the first 47 bits of a
// participant's GUID from its certificate's subject, and every peer verifies them in the
// handshake, so the writer GUID names its certificate. Always true without security. Logs each
// refused (sender, claim) once.
class SenderCheck {
 public:
  explicit SenderCheck(const BusOptions& options);
  bool speaksFor(const eprosima::fastrtps::rtps::GuidPrefix_t& sender, std::int32_t first,
                 std::int32_t count);
  bool enabled() const { return enabled_; }

 private:
  bool enabled_;
  std::map<std::pair<std::int32_t, std::int32_t>, std::array<std::uint8_t, 6>> heads_;
  std::set<std::pair<std::array<std::uint8_t, 6>, std::pair<std::int32_t, std::int32_t>>> told_;
};

}  // namespace corca::dds

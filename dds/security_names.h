// DDS-Security's names and documents for a corca fleet (issue 24 item 5, docs/security.md): the
// folder, certificate subject and partition of each process, and the governance and permissions
// documents that `corca keys` signs. Plain text, no Fast DDS, so that `corca keys` and
// `corca launch` use them without linking the adapter and the unit tests check them directly.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace corca::dds::security {

// The files of one process's folder (`corca keys DIR` writes DIR/<folder>/ for every process):
// everything a robot needs to join, so that each folder can be copied to its robot alone.
inline constexpr const char* kCaFile = "ca.pem";                    // identity and permissions CA
inline constexpr const char* kCertFile = "cert.pem";                // this process's certificate
inline constexpr const char* kKeyFile = "key.pem";                  // its private key
inline constexpr const char* kGovernanceFile = "governance.p7s";    // signed by the CA
inline constexpr const char* kPermissionsFile = "permissions.p7s";  // signed by the CA
std::vector<std::string> processFiles();

// A file of a process's folder that is missing or cannot be read: its message names it.
class SecurityFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// Throws SecurityFileError for the first file of `dir` that cannot be read.
void checkSecurityFolder(const std::string& dir);

enum class Role { kAgent, kSimHost, kCoordinator };

// Who a certificate speaks for. An agent block is named by its agents ("3", "0-3"): two blocks
// of a fleet never share a name, and the name is what the permissions and the readers check.
struct Identity {
  Role role = Role::kAgent;
  std::int32_t first = -1;  // an agent block's first agent; -1 for the sim host, coordinator
  std::int32_t count = 0;
  std::string folder() const;      // "agent-0-3", "simhost", "coordinator"
  std::string subject() const;     // the certificate's subject, "CN=corca-agent-0-3"
  std::string commonName() const;  // "corca-agent-0-3"
  // The partition all of this process's writers publish in: each its own, so that the
  // permissions, which name topics and partitions but not keys, can tell blocks apart.
  std::string partition() const;
};
Identity agentIdentity(std::int32_t first, std::int32_t count);
Identity simHostIdentity();
Identity coordinatorIdentity();
// The blocks of `agents` agents in processes of `perProcess` (as `corca launch` makes them).
std::vector<Identity> fleetIdentities(std::int32_t agents, std::int32_t perProcess);

// Governance for domains [domainMin, domainMax]: only authenticated participants join; discovery,
// liveliness and every corca topic are encrypted and access-controlled.
std::string governanceXml(int domainMin, int domainMax);
// The grant of `who`, valid from `notBefore` to `notAfter` ("YYYY-MM-DDThh:mm:ss", UTC).
std::string permissionsXml(const Identity& who, int domainMin, int domainMax,
                           const std::string& notBefore, const std::string& notAfter);

// The first 6 bytes of the GUID prefix that Fast DDS's PKI-DH gives a participant holding a
// certificate for `commonName` (DDS-Security 1.1, 9.3.2.1: bit 47 set, then the first 47 bits of
// the SHA-256 of the subject name), and that its peers verify in the handshake. A reader tells a
// sample's sender by it.
std::array<std::uint8_t, 6> guidHeadOf(const std::string& commonName);

}  // namespace corca::dds::security

// OpenSSL's X509_NAME, declared rather than included: most users never see a certificate.
struct X509_name_st;

namespace corca::dds::security {

// The subject name `corca keys` puts in a certificate for `commonName` (free with X509_NAME_free):
// the one definition, so that guidHeadOf hashes exactly the bytes the certificate holds.
X509_name_st* newSubjectName(const std::string& commonName);

}  // namespace corca::dds::security

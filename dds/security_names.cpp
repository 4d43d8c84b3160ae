#include "dds/security_names.h"

#include <openssl/evp.h>
#include <openssl/x509.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace corca::dds::security {
namespace {

std::string blockText(std::int32_t first, std::int32_t count) {
  if (count <= 1) return std::to_string(first);
  return std::to_string(first) + "-" + std::to_string(first + count - 1);
}

void domains(std::ostringstream& out, int domainMin, int domainMax, const char* indent) {
  out << indent << "<domains><id_range><min>" << domainMin << "</min><max>" << domainMax
      << "</max></id_range></domains>\n";
}

// One publish or subscribe criterion: these topics, in these partitions.
void criterion(std::ostringstream& out, const char* kind, const std::vector<std::string>& topics,
               const std::string& partition) {
  out << "        <" << kind << ">\n          <topics>";
  for (const std::string& t : topics) out << "<topic>" << t << "</topic>";
  out << "</topics>\n          <partitions><partition>" << partition
      << "</partition></partitions>\n        </" << kind << ">\n";
}

}  // namespace

std::vector<std::string> processFiles() {
  return {kCaFile, kCertFile, kKeyFile, kGovernanceFile, kPermissionsFile};
}

void checkSecurityFolder(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw SecurityFileError(dir + ": not a folder");
  for (const std::string& file : processFiles()) {
    const std::filesystem::path path = std::filesystem::path(dir) / file;
    std::ifstream in(path, std::ios::binary);
    char byte = 0;
    if (!in || !in.get(byte))
      throw SecurityFileError(path.string() + ": cannot read file (made by corca keys)");
  }
}

std::string Identity::commonName() const {
  switch (role) {
    case Role::kAgent:
      return "corca-agent-" + blockText(first, count);
    case Role::kSimHost:
      return "corca-simhost";
    case Role::kCoordinator:
      return "corca-coordinator";
  }
  return "corca";
}

std::string Identity::folder() const {
  return commonName().substr(6);  // without "corca-"
}

std::string Identity::subject() const {
  return "CN=" + commonName();
}

std::string Identity::partition() const {
  switch (role) {
    case Role::kAgent:
      return "corca/block/" + blockText(first, count);
    case Role::kSimHost:
      return "corca/simhost";
    case Role::kCoordinator:
      return "corca/coordinator";
  }
  return "corca";
}

Identity agentIdentity(std::int32_t first, std::int32_t count) {
  if (first < 0 || count < 1)
    throw std::invalid_argument("an agent block needs first >= 0, count >= 1");
  return {Role::kAgent, first, count};
}

Identity simHostIdentity() {
  return {Role::kSimHost, -1, 0};
}

Identity coordinatorIdentity() {
  return {Role::kCoordinator, -1, 0};
}

std::vector<Identity> fleetIdentities(std::int32_t agents, std::int32_t perProcess) {
  if (agents < 1 || perProcess < 1)
    throw std::invalid_argument("a fleet needs at least one agent and one agent per process");
  std::vector<Identity> out = {coordinatorIdentity(), simHostIdentity()};
  for (std::int32_t first = 0; first < agents; first += perProcess)
    out.push_back(agentIdentity(first, std::min(perProcess, agents - first)));
  return out;
}

std::string governanceXml(int domainMin, int domainMax) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-Security/20170801/"
         "omg_shared_ca_governance.xsd\">\n"
         "  <domain_access_rules>\n"
         "    <domain_rule>\n";
  domains(out, domainMin, domainMax, "      ");
  // No participant joins unauthenticated; discovery and liveliness go encrypted, so a stranger
  // learns nothing of the fleet's endpoints.
  out << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
         "      <topic_access_rules>\n"
         // corca's own topics: every reader and writer must be granted, every submessage
         // (data, heartbeats, acknowledgements) is encrypted and authenticated with AES-GCM.
         "        <topic_rule>\n"
         "          <topic_expression>corca/*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
         "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
         "        </topic_rule>\n"
         // The ROS 2 robot interface (docs/realtime.md) shares the participant: encrypted
         // between authenticated participants, but not access-controlled, since its topic names
         // are the deployment's.
         "        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>false</enable_read_access_control>\n"
         "          <enable_write_access_control>false</enable_write_access_control>\n"
         "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
         "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
         "        </topic_rule>\n"
         "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
  return out.str();
}

std::string permissionsXml(const Identity& who, int domainMin, int domainMax,
                           const std::string& notBefore, const std::string& notAfter) {
  std::vector<std::string> publish, subscribe;
  switch (who.role) {
    case Role::kAgent:
      // Its bundles to the sim host and to its peers' inboxes, its ready note and (wall clock)
      // its beacon: all in its own partition. It reads the setup, the ticks and its own inbox.
      publish = {"corca/states", "corca/ready", "corca/inbox/*", "corca/beacon"};
      subscribe = {"corca/setup", "corca/tick", "corca/inbox/" + std::to_string(who.first),
                   "corca/beacon"};
      break;
    case Role::kSimHost:
      publish = {"corca/tick", "corca/ready"};
      subscribe = {"corca/setup", "corca/ready", "corca/states", "corca/beacon"};
      break;
    case Role::kCoordinator:
      publish = {"corca/setup"};
      subscribe = {"corca/ready"};
      break;
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-Security/20170801/"
         "omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n"
      << "    <grant name=\"" << who.folder() << "\">\n"
      << "      <subject_name>" << who.subject() << "</subject_name>\n"
      << "      <validity><not_before>" << notBefore << "</not_before><not_after>" << notAfter
      << "</not_after></validity>\n"
      << "      <allow_rule>\n";
  domains(out, domainMin, domainMax, "        ");
  criterion(out, "publish", publish, who.partition());
  // Readers listen in every partition: which writers they match is the writers' grants' business.
  criterion(out, "subscribe", subscribe, "*");
  out << "      </allow_rule>\n"
         "      <default>DENY</default>\n"
         "    </grant>\n"
         "  </permissions>\n"
         "</dds>\n";
  return out.str();
}

X509_name_st* newSubjectName(const std::string& commonName) {
  X509_NAME* name = X509_NAME_new();
  if (!name || !X509_NAME_add_entry_by_txt(
                   name, "CN", MBSTRING_UTF8,
                   reinterpret_cast<const unsigned char*>(commonName.c_str()), -1, -1, 0)) {
    X509_NAME_free(name);
    throw std::runtime_error("OpenSSL cannot make the subject name " + commonName);
  }
  return name;
}

std::array<std::uint8_t, 6> guidHeadOf(const std::string& commonName) {
  std::unique_ptr<X509_NAME, decltype(&X509_NAME_free)> name(newSubjectName(commonName),
                                                             &X509_NAME_free);
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (!X509_NAME_digest(name.get(), EVP_sha256(), md, &length) || length < 6)
    throw std::runtime_error("OpenSSL cannot hash the subject name " + commonName);
  std::array<std::uint8_t, 6> head{};
  head[0] = static_cast<std::uint8_t>(0x80 | (md[0] >> 1));
  for (int i = 1; i < 6; ++i) head[i] = static_cast<std::uint8_t>((md[i - 1] << 7) | (md[i] >> 1));
  return head;
}

}  // namespace corca::dds::security

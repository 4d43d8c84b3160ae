#include "dds/security.h"

#include <openssl/pem.h>
#include <openssl/x509.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "dds/security_names.h"

namespace corca::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace sec = security;

std::string fileUri(const std::string& dir, const char* file) {
  return "file://" + std::filesystem::absolute(std::filesystem::path(dir) / file).string();
}

// The identity a certificate's common name stands for, when it is one `corca keys` makes.
std::string partitionOfName(const std::string& name) {
  if (name == sec::simHostIdentity().commonName()) return sec::simHostIdentity().partition();
  if (name == sec::coordinatorIdentity().commonName())
    return sec::coordinatorIdentity().partition();
  const std::string agent = "corca-agent-";
  if (name.rfind(agent, 0) == 0) return "corca/block/" + name.substr(agent.size());
  throw sec::SecurityFileError("certificate '" + name + "' is not one corca keys makes");
}

}  // namespace

std::string certificateName(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / sec::kCertFile).string();
  std::unique_ptr<FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "r"), &std::fclose);
  if (!file) throw sec::SecurityFileError(path + ": cannot read file");
  std::unique_ptr<X509, decltype(&X509_free)> cert(
      PEM_read_X509(file.get(), nullptr, nullptr, nullptr), &X509_free);
  if (!cert) throw sec::SecurityFileError(path + ": not a PEM certificate");
  char name[256] = {};
  if (X509_NAME_get_text_by_NID(X509_get_subject_name(cert.get()), NID_commonName, name,
                                sizeof name) <= 0)
    throw sec::SecurityFileError(path + ": the certificate has no common name");
  return name;
}

void applySecurity(fdds::DomainParticipantQos& qos, const BusOptions& options) {
  if (options.security.empty()) return;
  sec::checkSecurityFolder(options.security);
  const std::string& dir = options.security;
  auto& p = qos.properties().properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", fileUri(dir, sec::kCaFile));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", fileUri(dir, sec::kCertFile));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", fileUri(dir, sec::kKeyFile));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                 fileUri(dir, sec::kCaFile));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance",
                 fileUri(dir, sec::kGovernanceFile));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                 fileUri(dir, sec::kPermissionsFile));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

void applySecurity(fdds::PublisherQos& qos, const BusOptions& options) {
  if (options.security.empty()) return;
  const std::string partition = options.securityPartition.empty()
                                    ? partitionOfName(certificateName(options.security))
                                    : options.securityPartition;
  qos.partition().push_back(partition.c_str());
}

void applySecurity(fdds::SubscriberQos& qos, const BusOptions& options) {
  if (options.security.empty()) return;
  qos.partition().push_back("*");
}

void logAuthentication(const eprosima::fastrtps::rtps::ParticipantAuthenticationInfo& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
  std::ostringstream guid;
  guid << info.guid;
  if (info.status == Status::AUTHORIZED_PARTICIPANT)
    spdlog::info("authenticated participant {}", guid.str());
  else
    spdlog::warn("refused participant {}: its certificate or permissions are not this fleet's",
                 guid.str());
}

std::string securityRefusal(const BusOptions& options) {
  if (options.security.empty()) return "";
  return ": not granted to this process by " +
         (std::filesystem::path(options.security) / sec::kPermissionsFile).string();
}

SenderCheck::SenderCheck(const BusOptions& options) : enabled_(!options.security.empty()) {}

bool SenderCheck::speaksFor(const eprosima::fastrtps::rtps::GuidPrefix_t& sender,
                            std::int32_t first, std::int32_t count) {
  if (!enabled_) return true;
  const auto claim = std::make_pair(first, count);
  auto at = heads_.find(claim);
  if (at == heads_.end()) {
    const sec::Identity who =
        first < 0 ? sec::simHostIdentity() : sec::agentIdentity(first, std::max(count, 1));
    at = heads_.emplace(claim, sec::guidHeadOf(who.commonName())).first;
  }
  std::array<std::uint8_t, 6> head{};
  std::copy(sender.value, sender.value + head.size(), head.begin());
  if (head == at->second) return true;
  if (told_.emplace(head, claim).second) {
    spdlog::warn("ignoring a sample for {} from a participant without its certificate",
                 first < 0 ? std::string("the sim host")
                           : sec::agentIdentity(first, std::max(count, 1)).folder());
  }
  return false;
}

}  // namespace corca::dds

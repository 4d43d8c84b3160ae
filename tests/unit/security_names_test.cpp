// DDS-Security's names and documents (dds/security_names.h, issue 24 item 5): who each process
// is, and what its permissions grant. The grants are what keeps an agent to its own block.
#include "dds/security_names.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace corca::dds::security {
namespace {

// The text of the publish (or subscribe) criterion of a permissions document.
std::string grantSection(const std::string& xml, const std::string& kind) {
  const auto begin = xml.find("<" + kind + ">");
  const auto end = xml.find("</" + kind + ">");
  if (begin == std::string::npos || end == std::string::npos) return "";
  return xml.substr(begin, end - begin);
}

const char* kGrantFrom = "2026-01-01T00:00:00";
const char* kGrantTo = "2027-01-01T00:00:00";

TEST(SecurityNames, FleetIsCoordinatorSimHostAndLaunchsBlocks) {
  const auto fleet = fleetIdentities(10, 4);
  std::vector<std::string> folders;
  for (const Identity& who : fleet) folders.push_back(who.folder());
  EXPECT_EQ(folders, (std::vector<std::string>{"coordinator", "simhost", "agent-0-3", "agent-4-7",
                                               "agent-8-9"}));
  EXPECT_EQ(agentIdentity(3, 1).folder(), "agent-3");
  EXPECT_EQ(agentIdentity(3, 1).subject(), "CN=corca-agent-3");
  EXPECT_EQ(agentIdentity(4, 4).partition(), "corca/block/4-7");
  EXPECT_NE(agentIdentity(4, 4).partition(), agentIdentity(4, 5).partition());
  EXPECT_THROW(fleetIdentities(0, 1), std::invalid_argument);
  EXPECT_THROW(agentIdentity(-1, 1), std::invalid_argument);
}

TEST(SecurityNames, AgentPublishesOnlyInItsOwnPartitionAndNeverTheSimHostsTopics) {
  const std::string xml = permissionsXml(agentIdentity(4, 4), 0, 232, kGrantFrom, kGrantTo);
  const std::string publish = grantSection(xml, "publish");
  EXPECT_NE(publish.find("<topic>corca/states</topic>"), std::string::npos);
  EXPECT_NE(publish.find("<topic>corca/ready</topic>"), std::string::npos);
  EXPECT_NE(publish.find("<topic>corca/inbox/*</topic>"), std::string::npos);
  EXPECT_EQ(publish.find("corca/tick"), std::string::npos);
  EXPECT_EQ(publish.find("corca/setup"), std::string::npos);
  // Exactly one partition, its own.
  const std::regex partition("<partition>([^<]*)</partition>");
  std::vector<std::string> partitions;
  for (auto it = std::sregex_iterator(publish.begin(), publish.end(), partition);
       it != std::sregex_iterator(); ++it)
    partitions.push_back((*it)[1]);
  EXPECT_EQ(partitions, std::vector<std::string>{"corca/block/4-7"});
  // It reads its own inbox, nobody else's.
  const std::string subscribe = grantSection(xml, "subscribe");
  EXPECT_NE(subscribe.find("<topic>corca/inbox/4</topic>"), std::string::npos);
  EXPECT_EQ(subscribe.find("corca/inbox/*"), std::string::npos);
  EXPECT_EQ(subscribe.find("corca/states"), std::string::npos);
  EXPECT_NE(xml.find("<subject_name>CN=corca-agent-4-7</subject_name>"), std::string::npos);
  EXPECT_NE(xml.find("<default>DENY</default>"), std::string::npos);
  EXPECT_NE(xml.find(std::string("<not_after>") + kGrantTo), std::string::npos);
}

TEST(SecurityNames, SimHostTicksAndCoordinatorSetsUp) {
  const std::string simhost = permissionsXml(simHostIdentity(), 0, 232, kGrantFrom, kGrantTo);
  EXPECT_NE(grantSection(simhost, "publish").find("corca/tick"), std::string::npos);
  EXPECT_EQ(grantSection(simhost, "publish").find("corca/states"), std::string::npos);
  EXPECT_EQ(grantSection(simhost, "publish").find("corca/setup"), std::string::npos);
  const std::string coordinator = permissionsXml(coordinatorIdentity(), 5, 9, kGrantFrom, kGrantTo);
  EXPECT_EQ(grantSection(coordinator, "publish").find("corca/tick"), std::string::npos);
  EXPECT_NE(grantSection(coordinator, "publish").find("corca/setup"), std::string::npos);
  EXPECT_NE(coordinator.find("<min>5</min><max>9</max>"), std::string::npos);
}

TEST(SecurityNames, GovernanceAdmitsOnlyAuthenticatedAndEncrypts) {
  const std::string xml = governanceXml(0, 232);
  EXPECT_NE(xml.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(xml.find("<topic_expression>corca/*</topic_expression>"), std::string::npos);
  EXPECT_NE(xml.find("<enable_write_access_control>true"), std::string::npos);
  EXPECT_NE(xml.find("<data_protection_kind>ENCRYPT"), std::string::npos);
  EXPECT_EQ(xml.find("<data_protection_kind>NONE"), std::string::npos);
}

TEST(SecurityNames, GuidHeadIsTheSubjectsHashWithBit47Set) {
  const auto a = guidHeadOf("corca-agent-0");
  EXPECT_EQ(a, guidHeadOf("corca-agent-0"));
  EXPECT_NE(a, guidHeadOf("corca-agent-1"));
  EXPECT_NE(a, guidHeadOf("corca-agent-0-1"));
  for (const auto& name : {"corca-agent-0", "corca-simhost", "corca-coordinator"})
    EXPECT_EQ(guidHeadOf(name)[0] & 0x80, 0x80) << name;
}

TEST(SecurityNames, MissingFileOfAFolderIsNamed) {
  const auto dir = std::filesystem::temp_directory_path() / "corca-security-names-test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const std::string& file : processFiles()) std::ofstream(dir / file) << "x";
  EXPECT_NO_THROW(checkSecurityFolder(dir.string()));
  std::filesystem::remove(dir / kPermissionsFile);
  try {
    checkSecurityFolder(dir.string());
    FAIL() << "a folder without permissions passed";
  } catch (const SecurityFileError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / kPermissionsFile).string()), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(checkSecurityFolder((dir / "none").string()), SecurityFileError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace corca::dds::security

#include "dds/participant.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <tinyxml2.h>  // Fast DDS's own XML parser, linked with it

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <stdexcept>

#include "dds/security.h"
#include "dds/fault_transport.h"
#include "idl/corca_messagesPubSubTypes.h"

namespace corca::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::types::ReturnCode_t;

struct TopicSpec {
  const char* name;
  int depth;  // history per instance
};

// docs/dds-runtime.md, Topics and QoS: every topic is reliable and transient-local, so a process
// that matches late still gets what it needs (the setup, the ready notes, the initial states, the
// last tick). Depths: one setup, room for duplicate ready notes of one key, a few steps of states
// per process (lock- step keeps at most two in flight), the latest tick.
TopicSpec specOf(TopicKind kind) {
  switch (kind) {
    case TopicKind::kSetup:
      return {"corca/setup", 1};
    case TopicKind::kReady:
      // Two processes claiming the same block write the same key: the reader must keep both.
      return {"corca/ready", 8};
    case TopicKind::kStates:
      return {"corca/states", 8};
    case TopicKind::kTick:
      return {"corca/tick", 1};
    case TopicKind::kInbox:
      return {"corca/inbox", 8};
    case TopicKind::kBeacon:
      // Wall-clock runs: only the newest beacon of each process matters.
      return {"corca/beacon", 1};
  }
  return {"corca/unknown", 1};
}

fdds::TypeSupport typeOf(TopicKind kind) {
  switch (kind) {
    case TopicKind::kSetup:
      return fdds::TypeSupport(new idl::FleetSetupPubSubType());
    case TopicKind::kReady:
      return fdds::TypeSupport(new idl::ReadyPubSubType());
    case TopicKind::kStates:
      return fdds::TypeSupport(new idl::StateBundlePubSubType());
    case TopicKind::kTick:
      return fdds::TypeSupport(new idl::TickPubSubType());
    case TopicKind::kInbox:
    case TopicKind::kBeacon:
      return fdds::TypeSupport(new idl::StateBundlePubSubType());
  }
  return {};
}

// Fast DDS's default of 10 instances would silently hide all but ten processes; one instance per
// process (or per agent block) up to kMaxProcesses.
constexpr std::int32_t kMaxProcesses = 4096;

void applyLimits(fdds::ResourceLimitsQosPolicy& limits, TopicKind kind) {
  limits.max_instances = kMaxProcesses;
  limits.max_samples_per_instance = specOf(kind).depth;
  limits.max_samples = kMaxProcesses * specOf(kind).depth;
  // Samples are allocated as they come: a bundle type's maximum size (fastddsgen assumes 100
  // elements per sequence) times a preallocated pool per writer would cost megabytes per process.
  limits.allocated_samples = 2;
}

// Beacons are periodic and only the newest counts: best effort and volatile, so that a fleet's
// every-to-every topic costs no acknowledgements or heartbeats; a lost one is replaced by the
// next (docs/realtime.md).
void beaconQos(TopicKind kind, fdds::ReliabilityQosPolicy& reliability,
               fdds::DurabilityQosPolicy& durability) {
  if (kind != TopicKind::kBeacon) return;
  reliability.kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
  durability.kind = fdds::VOLATILE_DURABILITY_QOS;
}

Duration_t seconds(double s) {
  const auto whole = static_cast<std::int32_t>(s);
  return Duration_t(whole, static_cast<std::uint32_t>((s - whole) * 1e9));
}

// The QoS of a profile file's default participant profile (is_default_profile="true"). Fast DDS
// 2.9 loads the file but does not make that profile the factory's default QoS: a participant
// created with the default kept the built-in transports (UDP on every interface and shared
// memory, which crosses network namespaces) and discovery, whatever the file said. So the profile
// is looked up by its name, which only the file knows.
fdds::DomainParticipantQos profileQos(const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error("cannot read Fast DDS profile '" + file + "': " + doc.ErrorStr());
  const tinyxml2::XMLElement* root = doc.RootElement();
  const tinyxml2::XMLElement* profiles =
      root && std::string(root->Name()) == "dds" ? root->FirstChildElement("profiles") : root;
  std::string name;
  if (profiles)
    for (auto* p = profiles->FirstChildElement("participant"); p && name.empty();
         p = p->NextSiblingElement("participant"))
      if (p->BoolAttribute("is_default_profile") && p->Attribute("profile_name"))
        name = p->Attribute("profile_name");
  fdds::DomainParticipantQos qos;
  if (name.empty() ||
      fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(name, qos) !=
          ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("Fast DDS profile '" + file +
                             "' has no participant profile with is_default_profile=\"true\"");
  return qos;
}

fdds::DomainParticipantQos participantQos(const BusOptions& options) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = options.transport == "profile"
                                       ? profileQos(options.profileFile)
                                       : factory->get_default_participant_qos();
  qos.name(options.name);
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration = seconds(options.leaseSeconds);
  discovery.leaseDuration_announcementperiod = seconds(options.leaseSeconds / 4.0);
  if (options.transport == "udp") {
    // Loopback only: a test or a demo never sends a packet off the machine.
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.push_back("127.0.0.1");
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports = {udp};
  } else if (options.transport == "shm") {
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.push_back("127.0.0.1");
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports = {shm, udp};
  } else if (options.transport != "profile") {
    throw std::invalid_argument("unknown transport '" + options.transport +
                                "' (expected udp, shm or profile)");
  }
  applySecurity(qos, options);
  if (options.faults) installFaultTransport(qos, options);
  return qos;
}

}  // namespace

void Wakeup::notify() {
  {
    std::lock_guard lock(mutex_);
    ++count_;
  }
  cv_.notify_all();
}

std::uint64_t Wakeup::waitAfter(std::uint64_t seen, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  cv_.wait_for(lock, timeout, [&] { return count_ != seen; });
  return count_;
}

std::uint64_t Wakeup::count() const {
  std::lock_guard lock(mutex_);
  return count_;
}

class Participant::ReaderListener : public fdds::DataReaderListener {
 public:
  explicit ReaderListener(Wakeup& wakeup) : wakeup_(wakeup) {}
  void on_data_available(fdds::DataReader*) override { wakeup_.notify(); }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus&) override {
    wakeup_.notify();
  }

 private:
  Wakeup& wakeup_;
};

Participant::Participant(const BusOptions& options) : options_(options) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (options.transport == "profile") {
    if (options.profileFile.empty() ||
        factory->load_XML_profiles_file(options.profileFile) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot load Fast DDS profile '" + options.profileFile + "'");
    }
  }
  if (options.domain < 0 || options.domain > 232)
    throw std::invalid_argument("DDS domain must be 0 to 232, got " +
                                std::to_string(options.domain));
  participant_ = factory->create_participant(options.domain, participantQos(options), this,
                                             fdds::StatusMask::none());
  if (!participant_)
    throw std::runtime_error(options.security.empty()
                                 ? "cannot create a DDS participant"
                                 : "cannot create a DDS participant: Fast DDS refused the "
                                   "security files of " +
                                       options.security);
  fdds::PublisherQos publisherQos = fdds::PUBLISHER_QOS_DEFAULT;
  fdds::SubscriberQos subscriberQos = fdds::SUBSCRIBER_QOS_DEFAULT;
  applySecurity(publisherQos, options);
  applySecurity(subscriberQos, options);
  publisher_ = participant_->create_publisher(publisherQos);
  subscriber_ = participant_->create_subscriber(subscriberQos);
  if (!publisher_ || !subscriber_) throw std::runtime_error("cannot create DDS publisher");
  topics_.assign(6, nullptr);
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic(TopicKind kind) {
  auto& slot = topics_[static_cast<std::size_t>(kind)];
  if (slot) return slot;
  if (kind == TopicKind::kBeacon) {
    // Beacons are bundles: the type registered with the states topic.
    const std::string type = topic(TopicKind::kStates)->get_type_name();
    slot = participant_->create_topic(specOf(kind).name, type, fdds::TOPIC_QOS_DEFAULT);
    if (!slot) throw std::runtime_error(std::string("cannot create topic ") + specOf(kind).name);
    return slot;
  }
  fdds::TypeSupport type = typeOf(kind);
  // Type objects travel in discovery otherwise, and Fast DDS 2.9's type-object factory is not
  // safe against concurrent discovery threads (seen crashing); corca's types are fixed at build.
  type->auto_fill_type_object(false);
  type->auto_fill_type_information(false);
  type.register_type(participant_);
  slot =
      participant_->create_topic(specOf(kind).name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!slot) throw std::runtime_error(std::string("cannot create topic ") + specOf(kind).name);
  return slot;
}

fdds::Topic* Participant::inboxTopic(std::int32_t first) {
  auto& slot = inboxTopics_[first];
  if (slot) return slot;
  fdds::Topic* states = topic(TopicKind::kStates);  // registers the bundle type
  const std::string name = "corca/inbox/" + std::to_string(first);
  slot = participant_->create_topic(name, states->get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!slot) throw std::runtime_error("cannot create topic " + name);
  return slot;
}

fdds::DataWriter* Participant::writer(TopicKind kind) {
  return createWriter(topic(kind), kind);
}

fdds::DataWriter* Participant::inboxWriter(std::int32_t first) {
  auto& slot = inboxWriters_[first];
  if (!slot) slot = createWriter(inboxTopic(first), TopicKind::kInbox);
  return slot;
}

fdds::DataWriter* Participant::createWriter(fdds::Topic* topic, TopicKind kind) {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = specOf(kind).depth;
  applyLimits(qos.resource_limits(), kind);
  // A lost datagram is repaired after one heartbeat period; the default 3 s would stall a step.
  qos.reliable_writer_qos().times.heartbeatPeriod = seconds(0.05);
  qos.data_sharing().off();
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  beaconQos(kind, qos.reliability(), qos.durability());
  // The setup is large (the whole plan) and goes out in fragments.
  if (kind == TopicKind::kSetup) qos.publish_mode().kind = fdds::ASYNCHRONOUS_PUBLISH_MODE;
  fdds::DataWriter* w = publisher_->create_datawriter(topic, qos);
  if (!w)
    throw std::runtime_error("cannot create writer for " + topic->get_name() +
                             securityRefusal(options_));
  return w;
}

namespace {

fdds::DataReaderQos readerQos(TopicKind kind) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = specOf(kind).depth;
  applyLimits(qos.resource_limits(), kind);
  qos.data_sharing().off();
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  beaconQos(kind, qos.reliability(), qos.durability());
  return qos;
}

}  // namespace

fdds::DataReader* Participant::reader(TopicKind kind, Wakeup& wakeup) {
  listeners_.push_back(std::make_unique<ReaderListener>(wakeup));
  fdds::DataReader* r =
      subscriber_->create_datareader(topic(kind), readerQos(kind), listeners_.back().get());
  if (!r)
    throw std::runtime_error(std::string("cannot create reader for ") + specOf(kind).name +
                             securityRefusal(options_));
  return r;
}

fdds::DataReader* Participant::inboxReader(std::int32_t first, Wakeup& wakeup) {
  listeners_.push_back(std::make_unique<ReaderListener>(wakeup));
  fdds::DataReader* r = subscriber_->create_datareader(
      inboxTopic(first), readerQos(TopicKind::kInbox), listeners_.back().get());
  if (!r) throw std::runtime_error("cannot create the inbox reader");
  return r;
}

void Participant::onPeerChange(
    std::function<void(const eprosima::fastrtps::rtps::GuidPrefix_t&, bool)> callback) {
  std::lock_guard lock(peerMutex_);
  peerChange_ = std::move(callback);
}

eprosima::fastrtps::rtps::GuidPrefix_t Participant::prefix() const {
  return participant_->guid().guidPrefix;
}

void Participant::on_participant_discovery(
    fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  const bool gone =
      info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT;
  if (!gone && info.status != Status::DISCOVERED_PARTICIPANT) return;
  std::lock_guard lock(peerMutex_);
  if (peerChange_) peerChange_(info.info.m_guid.guidPrefix, gone);
}

void Participant::onParticipantAuthentication(
    fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  logAuthentication(info);
}

eprosima::fastrtps::rtps::GuidPrefix_t writerPrefix(const fdds::SampleInfo& info) {
  return info.sample_identity.writer_guid().guidPrefix;
}

}  // namespace corca::dds

// One DDS participant per process (docs/dds-runtime.md): the transport (UDP on 127.0.0.1 by
// default, shared memory, or a deployment's XML profile), the lease that tells peers when this
// process has gone, the corca topics with their QoS, and readers that wake a waiting thread.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "dds/bus_options.h"

namespace corca::dds {

// Wakes a thread waiting for data on any of several readers.
class Wakeup {
 public:
  void notify();
  // Waits until notify() was called after `seen` or `timeout` passes; returns the new count.
  std::uint64_t waitAfter(std::uint64_t seen, std::chrono::milliseconds timeout);
  std::uint64_t count() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t count_ = 0;
};

// kBeacon (wall-clock runs, docs/realtime.md): every process's states once a second, to all.
enum class TopicKind { kSetup, kReady, kStates, kTick, kInbox, kBeacon };

class Participant : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit Participant(const BusOptions& options);
  ~Participant() override;
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DataWriter* writer(TopicKind kind);
  // A reader whose new data notifies `wakeup`.
  eprosima::fastdds::dds::DataReader* reader(TopicKind kind, Wakeup& wakeup);
  // The inbox of the agent process whose first agent is `first` (topic "corca/inbox/<first>"):
  // bundles addressed to its agents. One topic per process, so a bundle travels only to the
  // processes that need it: no other reader is matched, nothing is sent to anyone else.
  eprosima::fastdds::dds::DataWriter* inboxWriter(std::int32_t first);
  eprosima::fastdds::dds::DataReader* inboxReader(std::int32_t first, Wakeup& wakeup);

  // Called from a Fast DDS thread when a remote participant is gone (lease expired or it left:
  // gone = true) or is (re)discovered (gone = false); a participant dropped under load comes back.
  void onPeerChange(
      std::function<void(const eprosima::fastrtps::rtps::GuidPrefix_t&, bool gone)> callback);
  eprosima::fastrtps::rtps::GuidPrefix_t prefix() const;
  // The Fast DDS participant itself, for endpoints that are not corca topics (the ROS 2 robot
  // interface, dds/robot_link.h): one participant per process, whatever it talks to.
  eprosima::fastdds::dds::DomainParticipant* domainParticipant() const { return participant_; }

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  // With --security: each peer's authentication, logged (dds/security.h).
  void onParticipantAuthentication(
      eprosima::fastdds::dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

 private:
  class ReaderListener;
  eprosima::fastdds::dds::Topic* topic(TopicKind kind);
  eprosima::fastdds::dds::Topic* inboxTopic(std::int32_t first);
  eprosima::fastdds::dds::DataWriter* createWriter(eprosima::fastdds::dds::Topic* topic,
                                                   TopicKind kind);

  BusOptions options_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::vector<eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::int32_t, eprosima::fastdds::dds::Topic*> inboxTopics_;
  std::map<std::int32_t, eprosima::fastdds::dds::DataWriter*> inboxWriters_;
  std::vector<std::unique_ptr<ReaderListener>> listeners_;
  std::mutex peerMutex_;
  std::function<void(const eprosima::fastrtps::rtps::GuidPrefix_t&, bool)> peerChange_;
};

// The participant prefix of the writer that sent a sample (to tell processes apart).
eprosima::fastrtps::rtps::GuidPrefix_t writerPrefix(const eprosima::fastdds::dds::SampleInfo& info);

}  // namespace corca::dds

#include "dds/fault_transport.h"

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <spdlog/fmt/fmt.h>

#include <condition_variable>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>

#include "dds/rtps_peek.h"

namespace corca::dds {
namespace {

namespace frtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::octet;
using SteadyClock = std::chrono::steady_clock;

struct FaultyUdpDescriptor : frtps::ChainingTransportDescriptor {
  FaultyUdpDescriptor(std::shared_ptr<frtps::TransportDescriptorInterface> udp,
                      std::shared_ptr<FaultLinks> faultLinks)
      : ChainingTransportDescriptor(std::move(udp)), links(std::move(faultLinks)) {}
  frtps::TransportInterface* create_transport() const override;
  std::shared_ptr<FaultLinks> links;
};

// A copy of a received datagram on its way to Fast DDS's receiver of its channel.
struct DelayedDatagram {
  frtps::TransportReceiverInterface* next = nullptr;
  std::vector<octet> bytes;
  Locator_t local;
  Locator_t remote;
};

class FaultyUdpTransport : public frtps::ChainingTransport {
 public:
  explicit FaultyUdpTransport(const FaultyUdpDescriptor& descriptor)
      : ChainingTransport(descriptor),
        descriptor_(descriptor),
        links_(descriptor.links),
        epoch_(SteadyClock::now()),
        timer_([this] { deliverLoop(); }) {}

  ~FaultyUdpTransport() override { stop(); }

  frtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }

  void shutdown() override {
    stop();
    low_level_transport_->shutdown();
  }

  // Sends unchanged: the receiver faults what it gets, so a send never waits.
  bool send(eprosima::fastrtps::rtps::SenderResource* low, const octet* buffer, uint32_t size,
            eprosima::fastrtps::rtps::LocatorsIterator* begin,
            eprosima::fastrtps::rtps::LocatorsIterator* end,
            const SteadyClock::time_point& timeout) override {
    return low->send(buffer, size, begin, end, timeout);
  }

  void receive(frtps::TransportReceiverInterface* next, const octet* buffer, uint32_t size,
               const Locator_t& local, const Locator_t& remote) override {
    const RtpsPeek peek = peekRtps(buffer, size);
    std::optional<FaultLinks::Verdict> verdict;
    if (peek.rtps && peek.user) verdict = links_->judge(peek.sender);
    if (!verdict) {
      next->OnDataReceived(buffer, size, local, remote);
      return;
    }
    const faults::Fate& fate = verdict->fate;
    bool queued = false;
    for (int c = 0; c < fate.copies; ++c) {
      const double wallDelay = fate.delayS[static_cast<std::size_t>(c)] / verdict->speed;
      {
        std::lock_guard lock(mutex_);
        if (wallDelay > 0.0 && !closed(local)) {
          queue_.push(
              secondsNow() + wallDelay,
              DelayedDatagram{next, std::vector<octet>(buffer, buffer + size), local, remote});
          queued = true;
          continue;
        }
      }
      next->OnDataReceived(buffer, size, local, remote);
    }
    if (queued) wake_.notify_one();
  }

  bool OpenInputChannel(const Locator_t& locator, frtps::TransportReceiverInterface* receiver,
                        uint32_t maxMessageSize) override {
    {
      std::lock_guard lock(mutex_);
      std::erase_if(closed_, [&](const Locator_t& c) { return matches(c, locator); });
    }
    return ChainingTransport::OpenInputChannel(locator, receiver, maxMessageSize);
  }

  // Fast DDS closes a channel before it destroys the receiver behind it: nothing queued for the
  // channel may reach that receiver afterwards.
  bool CloseInputChannel(const Locator_t& locator) override {
    {
      std::unique_lock lock(mutex_);
      closed_.push_back(locator);
      queue_.dropIf([&](const DelayedDatagram& d) { return matches(d.local, locator); });
      idle_.wait(lock, [&] { return !delivering_ || !matches(deliveringLocal_, locator); });
    }
    return ChainingTransport::CloseInputChannel(locator);
  }

 private:
  double secondsNow() const {
    return std::chrono::duration<double>(SteadyClock::now() - epoch_).count();
  }

  bool matches(const Locator_t& a, const Locator_t& b) const {
    return a.kind == b.kind && low_level_transport_->DoInputLocatorsMatch(a, b);
  }

  bool closed(const Locator_t& local) const {
    for (const Locator_t& c : closed_)
      if (matches(c, local)) return true;
    return false;
  }

  void stop() {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      stopping_ = true;
      queue_.dropIf([](const DelayedDatagram&) { return true; });
    }
    wake_.notify_all();
    if (timer_.joinable()) timer_.join();
  }

  // The timer thread: hands each queued copy to its channel's receiver when it falls due.
  void deliverLoop() {
    std::unique_lock lock(mutex_);
    std::vector<DelayedDatagram> due;
    while (!stopping_) {
      const std::optional<double> next = queue_.nextDue();
      if (!next) {
        wake_.wait(lock);
        continue;
      }
      if (*next > secondsNow()) {
        wake_.wait_until(lock, epoch_ + std::chrono::duration_cast<SteadyClock::duration>(
                                            std::chrono::duration<double>(*next)));
        continue;
      }
      due.clear();
      queue_.take(secondsNow(), due);
      for (DelayedDatagram& d : due) {
        if (stopping_ || closed(d.local)) continue;
        delivering_ = true;
        deliveringLocal_ = d.local;
        lock.unlock();
        d.next->OnDataReceived(d.bytes.data(), static_cast<uint32_t>(d.bytes.size()), d.local,
                               d.remote);
        lock.lock();
        delivering_ = false;
        idle_.notify_all();
      }
    }
  }

  FaultyUdpDescriptor descriptor_;
  std::shared_ptr<FaultLinks> links_;
  SteadyClock::time_point epoch_;
  std::mutex mutex_;
  std::condition_variable wake_;  // a copy queued, or stop
  std::condition_variable idle_;  // a delivery ended
  faults::DueQueue<DelayedDatagram> queue_;
  std::vector<Locator_t> closed_;
  bool delivering_ = false;
  Locator_t deliveringLocal_;
  bool stopping_ = false;
  std::thread timer_;  // last: it starts once everything above exists
};

frtps::TransportInterface* FaultyUdpDescriptor::create_transport() const {
  return new FaultyUdpTransport(*this);
}

}  // namespace

FaultLinks::FaultLinks(faults::FaultSpec spec, std::int32_t self)
    : fates_(std::move(spec)), self_(self) {}

void FaultLinks::setProcesses(const std::vector<std::int32_t>& first,
                              const std::vector<std::uint8_t>& prefixes) {
  std::map<membership::PeerId, std::int32_t> processes;
  for (std::size_t p = 0; p < first.size() && 12 * (p + 1) <= prefixes.size(); ++p) {
    membership::PeerId id{};
    std::copy(prefixes.begin() + static_cast<std::ptrdiff_t>(12 * p),
              prefixes.begin() + static_cast<std::ptrdiff_t>(12 * (p + 1)), id.begin());
    processes[id] = first[p];
  }
  std::lock_guard lock(mutex_);
  processes_ = std::move(processes);
}

void FaultLinks::setClock(std::chrono::steady_clock::time_point cycle0, double speed) {
  std::lock_guard lock(mutex_);
  cycle0_ = cycle0;
  speed_ = speed;
}

std::optional<FaultLinks::Verdict> FaultLinks::judge(const membership::PeerId& sender) {
  std::lock_guard lock(mutex_);
  const auto it = processes_.find(sender);
  if (it == processes_.end() || it->second == self_ || !cycle0_) return std::nullopt;
  const double runTime =
      speed_ * std::chrono::duration<double>(SteadyClock::now() - *cycle0_).count();
  return Verdict{fates_.next(it->second, self_, runTime), speed_};
}

faults::FaultTally FaultLinks::tally() const {
  std::lock_guard lock(mutex_);
  return fates_.tally();
}

std::string FaultLinks::summary() const {
  const faults::FaultTally t = tally();
  return fmt::format(
      "fault transport: {} agent-to-agent datagrams received, {} lost ({:.1f}%), {} duplicated, "
      "mean delay {:.1f} ms of run time",
      t.datagrams, t.lost, 100.0 * t.lossRate(), t.duplicated, 1e3 * t.meanDelayS());
}

std::shared_ptr<FaultLinks> faultLinksFor(const faults::FaultSpec& spec, std::int32_t first) {
  if (spec.none()) return nullptr;
  return std::make_shared<FaultLinks>(spec, first);
}

void installFaultTransport(eprosima::fastdds::dds::DomainParticipantQos& qos,
                           const BusOptions& options) {
  if (options.transport != "udp")
    throw std::invalid_argument("--fault acts inside the UDP transport: not with --transport " +
                                options.transport);
  for (auto& transport : qos.transport().user_transports)
    if (std::dynamic_pointer_cast<frtps::UDPv4TransportDescriptor>(transport))
      transport = std::make_shared<FaultyUdpDescriptor>(transport, options.faults);
}

}  // namespace corca::dds

#include "dds/ready_roster.h"

#include <algorithm>
#include <stdexcept>

namespace corca::dds {

membership::PeerId peerOf(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  static_assert(eprosima::fastrtps::rtps::GuidPrefix_t::size == membership::PeerId{}.size());
  membership::PeerId peer;
  std::copy(prefix.value, prefix.value + prefix.size, peer.begin());
  return peer;
}

membership::ReadyNote noteOf(const idl::Ready& note) {
  return {note.first_agent(), note.agent_count(), note.run_id(), note.pid()};
}

void ReadyRoster::add(const idl::Ready& note, const eprosima::fastrtps::rtps::GuidPrefix_t& from) {
  if (auto refusal = roster_.add(noteOf(note), peerOf(from))) throw std::runtime_error(*refusal);
}

}  // namespace corca::dds

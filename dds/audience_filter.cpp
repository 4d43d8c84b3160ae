#include "dds/audience_filter.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <charconv>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "common/protocol/audience.h"

namespace corca::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

bool parseInt(const char* text, std::int32_t& out) {
  if (!text) return false;
  const std::string_view s(text);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

class AudienceFilter final : public fdds::IContentFilter {
 public:
  AudienceFilter(std::int32_t first, std::int32_t count) : first_(first), count_(count) {}

  // Reads the bundle's header fields in their wire order (idl/corca_messages.idl) and stops
  // at the audience; a payload that does not decode is not for anyone.
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&,
                const GUID_t&) const override {
    try {
      eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload.data), payload.length);
      eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                                 eprosima::fastcdr::Cdr::DDS_CDR);
      cdr.read_encapsulation();
      std::int32_t firstAgent = 0;
      std::int64_t step = 0;
      std::vector<std::uint64_t> words;
      cdr >> firstAgent >> step >> words;
      return AgentSet::fromWords(std::move(words)).intersects(first_, count_);
    } catch (const std::exception&) {
      return false;
    }
  }

  std::int32_t first_;
  std::int32_t count_;
};

class AudienceFilterFactory final : public fdds::IContentFilterFactory {
 public:
  ReturnCode create_content_filter(const char*, const char*, const fdds::TopicDataType*,
                                   const char*, const ParameterSeq& parameters,
                                   fdds::IContentFilter*& instance) override {
    std::int32_t first = 0;
    std::int32_t count = 0;
    if (parameters.length() != 2 || !parseInt(parameters[0], first) ||
        !parseInt(parameters[1], count) || first < 0 || count <= 0) {
      return ReturnCode::RETCODE_BAD_PARAMETER;
    }
    if (instance) {
      auto* filter = static_cast<AudienceFilter*>(instance);
      filter->first_ = first;
      filter->count_ = count;
    } else {
      instance = new AudienceFilter(first, count);
    }
    return ReturnCode::RETCODE_OK;
  }

  ReturnCode delete_content_filter(const char*, fdds::IContentFilter* instance) override {
    delete static_cast<AudienceFilter*>(instance);
    return ReturnCode::RETCODE_OK;
  }
};

}  // namespace

void registerAudienceFilter(fdds::DomainParticipant& participant) {
  // One factory serves every participant of the process; it holds no per-participant state.
  static AudienceFilterFactory factory;
  const ReturnCode rc = participant.register_content_filter_factory(kAudienceFilterClass, &factory);
  if (rc != ReturnCode::RETCODE_OK && rc != ReturnCode::RETCODE_PRECONDITION_NOT_MET)
    throw std::runtime_error("cannot register the audience filter with Fast DDS");
}

}  // namespace corca::dds

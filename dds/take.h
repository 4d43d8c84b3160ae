// Draining a reader: every valid sample waiting in it, with its sample info.
#pragma once

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <utility>
#include <vector>

namespace corca::dds {

template <class T>
std::vector<std::pair<T, eprosima::fastdds::dds::SampleInfo>> takeAll(
    eprosima::fastdds::dds::DataReader* reader) {
  std::vector<std::pair<T, eprosima::fastdds::dds::SampleInfo>> out;
  T sample;
  eprosima::fastdds::dds::SampleInfo info;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) out.emplace_back(sample, info);
  }
  return out;
}

}  // namespace corca::dds

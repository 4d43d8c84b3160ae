// io/record_io.h: a record is on disk frame by frame as it is written, so a process killed at
// any moment leaves a record that reads up to its last frame (issue 24, item 4).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/record_io.h"

namespace corca::io {
namespace {

proto::RecordHeader twoAgentsOnATwoByTwoMap() {
  proto::RecordHeader header;
  header.set_agents(2);
  header.set_map_width(2);
  header.set_map_height(2);
  header.set_blocked(std::string(4, '\0'));
  header.set_cell_size(1.0);
  for (const float v : {0.5f, 0.5f, 1.5f, 1.5f}) header.add_goals(v);
  return header;
}

proto::RecordFrame frameAt(std::int64_t step) {
  proto::RecordFrame frame;
  frame.set_step(step);
  for (const float v : {0.5f, 1.5f, 1.5f, 0.5f}) frame.add_positions(v);
  frame.set_modes(std::string(2, '\0'));
  return frame;
}

TEST(RecordWriter, EveryWrittenFrameIsOnDiskBeforeTheRecordIsFinished) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("corca-record-writer-" + std::to_string(::getpid()) + ".rec");
  {
    RecordWriter writer(path.string(), twoAgentsOnATwoByTwoMap());
    writer.write(frameAt(0));
    writer.write(frameAt(5));
    // Read while the writer is still open, as after a SIGKILL: nothing waits in a buffer.
    std::vector<std::int64_t> steps;
    readRecord(path.string(), [&](const proto::RecordFrame& f) { steps.push_back(f.step()); });
    EXPECT_EQ(steps, (std::vector<std::int64_t>{0, 5}));
    writer.write(frameAt(9));
    steps.clear();
    readRecord(path.string(), [&](const proto::RecordFrame& f) { steps.push_back(f.step()); });
    EXPECT_EQ(steps, (std::vector<std::int64_t>{0, 5, 9}));
    writer.finish();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace corca::io

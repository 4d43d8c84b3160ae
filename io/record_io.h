// Run records on disk: length-delimited Protobuf frames (record.proto), written while a run goes
// and read back by `corca render` and the replay tools.
#pragma once

#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/proto/record.pb.h"

namespace google::protobuf {
class MessageLite;
}

namespace corca::io {

class RecordWriter {
 public:
  // `shownAs`: the name errors give, when `path` is a temporary file (io/output_file.h).
  RecordWriter(const std::string& path, const proto::RecordHeader& header,
               const std::string& shownAs = "");
  ~RecordWriter();
  void write(const proto::RecordFrame& frame);
  // Flushes and closes the file; throws std::runtime_error when any of it failed (a full disk).
  // Without it the destructor still flushes, but cannot report a failure.
  void finish();

 private:
  void put(const google::protobuf::MessageLite& message);
  std::string path_;
  std::ofstream out_;
};

// The full per-agent picture of a run at one frame: frames carry waypoints and tokens only for
// the agents whose values changed, and this carries the others over.
struct RecordState {
  std::vector<float> waypoints;  // x0, y0, x1, y1, ...
  std::vector<int> tokenCorridor;
  std::vector<long long> tokenClaimStep;
  std::vector<int> tokenStatus;
  std::vector<int> tokenDirection;
  void apply(const proto::RecordFrame& frame);
};

// Calls onFrame for every frame in file order; returns the header. Throws InputError on a
// truncated or foreign file, on a file that is not a regular file, and on a header or frame whose
// sizes or numbers do not hold together (agent count, map size, blocked cells, goals, routes and
// corridors on the map, positions finite and one per agent, agent ids in range): every frame
// handed to onFrame has exactly 2 * header.agents() finite positions and header.agents() modes.
proto::RecordHeader readRecord(const std::string& path,
                               const std::function<void(const proto::RecordFrame&)>& onFrame);

}  // namespace corca::io

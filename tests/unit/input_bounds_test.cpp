// Issue 24, item 1: conversions of far-off positions stay defined, inputs are read with bounds,
// and outputs are written whole or not at all.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/geometry/vec2.h"
#include "common/map/grid.h"
#include "common/map/input_error.h"
#include "io/input_file.h"
#include "io/output_file.h"

namespace corca {
namespace {

namespace fs = std::filesystem;

TEST(FloorToInt, FarOffAndNaNAreClampedNotUndefined) {
  EXPECT_EQ(floorToInt(2.5), 2);
  EXPECT_EQ(floorToInt(-2.5), -3);
  EXPECT_EQ(floorToInt(1e300), 1 << 30);
  EXPECT_EQ(floorToInt(-1e300), -(1 << 30));
  EXPECT_EQ(floorToInt(std::numeric_limits<double>::infinity()), 1 << 30);
  EXPECT_EQ(floorToInt(std::nan("")), -(1 << 30));
}

TEST(FloorToInt, CellsOfAFarPointLeaveRoomToLoopOver) {
  // A loop from cellAt(p - r) to cellAt(p + r) must end even for a point past 2^31 m.
  const Grid grid(2, 2, std::vector<std::uint8_t>(4, 0), 1.0);
  const Cell hi = grid.cellAt(Vec2(1e12, 1e12));
  EXPECT_LT(hi.x, std::numeric_limits<int>::max());
  EXPECT_FALSE(grid.inBounds(hi));
}

class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("corca-files-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t entries() const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) n += e.exists() ? 1 : 0;
    return n;
  }
  fs::path dir_;
};

TEST_F(Files, FifoAndDeviceAreRefusedNotRead) {
  const fs::path fifo = dir_ / "fifo.map";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(io::readInputFile(fifo.string()), InputError);
  EXPECT_THROW(io::readInputFile("/dev/zero"), InputError);
  EXPECT_THROW(io::readInputFile(dir_.string()), InputError);
}

TEST_F(Files, ReadIsBounded) {
  std::ofstream(dir_ / "big") << std::string(100, 'x');
  EXPECT_EQ(io::readInputFile((dir_ / "big").string(), 100).size(), 100u);
  EXPECT_THROW(io::readInputFile((dir_ / "big").string(), 99), InputError);
}

TEST_F(Files, AtomicWriteReplacesWholeAndLeavesNoTemporary) {
  const std::string path = (dir_ / "out.json").string();
  std::ofstream(path) << "old";
  io::writeFileAtomically(path, "new\n");
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "new");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(Files, UncommittedOutputLeavesTheTargetAlone) {
  const std::string path = (dir_ / "out.rec").string();
  std::ofstream(path) << "old";
  {
    io::OutputFile out(path);
    std::ofstream(out.tempPath()) << "half";
  }
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "old");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(Files, FailedWritesThrow) {
  EXPECT_THROW(io::writeFileAtomically("/dev/full", "x"), std::runtime_error);
  EXPECT_THROW(io::checkOutputPath((dir_ / "no-such-dir" / "r.json").string()), std::runtime_error);
  EXPECT_THROW(io::checkOutputPath(dir_.string()), std::runtime_error);
  EXPECT_NO_THROW(io::checkOutputPath((dir_ / "r.json").string()));
}

TEST_F(Files, SameFileSeesThroughSpellings) {
  std::ofstream(dir_ / "a.map") << "x";
  EXPECT_TRUE(io::sameFile((dir_ / "a.map").string(), (dir_ / "." / "a.map").string()));
  EXPECT_FALSE(io::sameFile((dir_ / "a.map").string(), (dir_ / "b.map").string()));
}

}  // namespace
}  // namespace corca

// mesofrac::io: an HDF5 round trip keeps every value and shape bit for bit, and atomic output
// leaves either the complete new file or the previous one, never a partial one.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "mesofrac/io/atomic_output.hpp"
#include "mesofrac/io/hdf5_file.hpp"

using namespace mesofrac::io;
namespace fs = std::filesystem;

TEST(Hdf5File, RoundTripKeepsValuesShapesAndAttributes) {
  const std::string name = "io_round_trip.h5";
  const std::vector<double> matrix = {1.0, -2.5, 1e-300, std::numeric_limits<double>::max(), 0.1, -0.0};
  {
    Hdf5File f(name, Hdf5File::Mode::Create);
    f.writeDoubles("/a/matrix", matrix.data(), {2, 3});
    f.writeInt64s("/a/ints", std::vector<std::int64_t>{-1, 0, 1LL << 40});
    f.writeString("/text", "two\nlines: ü");
    f.writeAttribute("/a/matrix", "unit", std::string("m"));
    f.writeAttribute("/a/matrix", "scale", 0.25);
    f.writeAttribute("/a", "count", static_cast<std::int64_t>(7));
    f.close();
  }
  const Hdf5File f(name, Hdf5File::Mode::ReadOnly);
  std::vector<std::size_t> dims;
  const std::vector<double> back = f.readDoubles("/a/matrix", &dims);
  ASSERT_EQ(dims, (std::vector<std::size_t>{2, 3}));
  for (std::size_t i = 0; i < matrix.size(); ++i) EXPECT_EQ(std::memcmp(&back[i], &matrix[i], sizeof(double)), 0) << i;
  EXPECT_EQ(f.readInt64s("/a/ints"), (std::vector<std::int64_t>{-1, 0, 1LL << 40}));
  EXPECT_EQ(f.readString("/text"), "two\nlines: ü");
  EXPECT_EQ(f.readStringAttribute("/a/matrix", "unit"), "m");
  EXPECT_EQ(f.readDoubleAttribute("/a/matrix", "scale"), 0.25);
  EXPECT_EQ(f.readInt64Attribute("/a", "count"), 7);
  EXPECT_TRUE(f.exists("/a/ints"));
  EXPECT_FALSE(f.exists("/a/nothing"));
  EXPECT_TRUE(f.hasAttribute("/a", "count"));
  EXPECT_FALSE(f.hasAttribute("/a", "other"));
  EXPECT_THROW(f.readDoubles("/a/nothing"), Hdf5Error);
}

// A file being created reaches the disk only through close(): one abandoned on the way (an
// exception) leaves nothing, and an earlier file of that name untouched.
TEST(Hdf5File, UnclosedFileBeingCreatedIsDiscarded) {
  const std::string name = "io_discarded.h5";
  std::remove(name.c_str());
  {
    Hdf5File f(name, Hdf5File::Mode::Create);
    f.writeDoubles("/x", std::vector<double>{1.0, 2.0});
  }
  EXPECT_FALSE(fs::exists(name));
  {
    std::ofstream(name) << "earlier";
  }
  {
    Hdf5File f(name, Hdf5File::Mode::Create);
    f.writeDoubles("/x", std::vector<double>{1.0, 2.0});
  }
  std::ifstream in(name);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "earlier");
}

// A write the file system refuses is an OutputError naming the file and the system's reason.
TEST(Hdf5File, RefusedWriteIsAnOutputErrorWithTheReason) {
  Hdf5File f("/dev/full", Hdf5File::Mode::Create);
  f.writeDoubles("/x", std::vector<double>(1000, 1.0));
  try {
    f.close();
    FAIL() << "no error writing to /dev/full";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("'/dev/full': No space left on device"), std::string::npos) << e.what();
  }
}

TEST(Hdf5File, MissingFileIsAnErrorNamingIt) {
  try {
    Hdf5File f("no_such_dir/none.h5", Hdf5File::Mode::ReadOnly);
    ADD_FAILURE() << "opened a missing file";
  } catch (const Hdf5Error& e) {
    EXPECT_NE(std::string(e.what()).find("none.h5"), std::string::npos) << e.what();
  }
}

TEST(AtomicOutput, CommitReplacesTheFileAndAnAbandonedWriteLeavesThePreviousOne) {
  const std::string name = "io_atomic.txt";
  fs::remove(name);  // from an earlier run of this test
  {
    AtomicOutput out({name});
    std::ofstream(out.temporaryName(0)) << "first";
    EXPECT_NE(out.temporaryName(0), name);
    EXPECT_FALSE(fs::exists(name)) << "nothing at the final name before the commit";
    out.commit();
  }
  std::string text;
  std::getline(std::ifstream(name), text);
  EXPECT_EQ(text, "first");
  std::string temporary;
  {
    AtomicOutput out({name});
    temporary = out.temporaryName(0);
    std::ofstream(temporary) << "second, never committed";
  }  // as if the write failed half way: the destructor cleans up
  EXPECT_FALSE(fs::exists(temporary));
  std::getline(std::ifstream(name), text);
  EXPECT_EQ(text, "first") << "the previous complete file is untouched";
}

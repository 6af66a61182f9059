#include "core/spool.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

namespace jointsim::core {
namespace {

// The process's open files that are deleted temporaries ("... (deleted)" in /proc/self/fd).
int DeletedFilesOpen() {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) {
    std::error_code ec;
    const auto target = std::filesystem::read_symlink(entry.path(), ec).string();
    if (!ec && target.find("(deleted)") != std::string::npos) ++n;
  }
  return n;
}

std::string Contents(const Spool& spool) {
  std::ostringstream out;
  spool.WriteTo(out);
  return out.str();
}

TEST(Spool, KeepsEveryByteInOrderAcrossFlushes) {
  Spool spool(7);  // a tiny buffer: most appends cross a flush
  std::string expected;
  for (int i = 0; i < 1000; ++i) {
    const std::string piece = std::to_string(i * 7919) + (i % 3 == 0 ? "\n" : ",");
    spool.Append(piece);
    expected += piece;
  }
  EXPECT_EQ(spool.size(), expected.size());
  EXPECT_EQ(Contents(spool), expected);
  // Reading does not end the spool: appending goes on after it.
  spool.Append("tail");
  EXPECT_EQ(Contents(spool), expected + "tail");
}

TEST(Spool, UsesOneUnnamedFileOnlyOnceTheBufferFills) {
  const int before = DeletedFilesOpen();
  {
    Spool spool(64);
    spool.Append(std::string(63, 'a'));
    EXPECT_EQ(DeletedFilesOpen(), before) << "a short run never touches the disk";
    spool.Append("bc");
    EXPECT_EQ(DeletedFilesOpen(), before + 1) << "the file has no name: nothing to leave behind";
    spool.Append(std::string(1000, 'd'));
    EXPECT_EQ(DeletedFilesOpen(), before + 1);
    EXPECT_EQ(Contents(spool), std::string(63, 'a') + "bc" + std::string(1000, 'd'));
  }
  EXPECT_EQ(DeletedFilesOpen(), before) << "closed with the spool";
}

TEST(Spool, EmptyWritesNothing) {
  Spool spool;
  EXPECT_TRUE(spool.empty());
  EXPECT_EQ(Contents(spool), "");
}

TEST(SpooledVector, LoadsTheSameBitsItWasGiven) {
  SpooledVector<double> series;
  std::vector<double> expected;
  for (int i = 0; i < 100000; ++i) {  // 800 kB: many flushes of the 16 kB buffer
    const double v = std::sin(i * 0.001) * 1e3 + (i % 17 == 0 ? NAN : 0.0);
    series.push_back(v);
    expected.push_back(v);
  }
  ASSERT_EQ(series.size(), expected.size());
  const std::vector<double> loaded = series.Load();
  ASSERT_EQ(loaded.size(), expected.size());
  for (size_t i = 0; i < loaded.size(); ++i) {
    if (std::isnan(expected[i])) {
      EXPECT_TRUE(std::isnan(loaded[i])) << i;
    } else {
      ASSERT_EQ(loaded[i], expected[i]) << i;
    }
  }
}

}  // namespace
}  // namespace jointsim::core

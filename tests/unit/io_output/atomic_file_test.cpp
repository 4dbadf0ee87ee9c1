// write_file_atomically: the target is either the old or the complete new content, never a part,
// and no temporary is left behind.
#include "ryushi/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <ostream>

#include "ryushi/core/error.hpp"
#include "unit/io_output/test_support.hpp"

namespace ryushi::io {
namespace {

using test::read_all;
using test::ScratchDir;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AtomicFile, WritesTheContentAndLeavesNoTemporary) {
  ScratchDir dir;
  const std::string big(3'000'000, 'x');
  write_file_atomically(dir / "t.bin", [&](std::ostream& out) { out << "head" << big << "tail"; });
  EXPECT_EQ(read_all(dir / "t.bin"), "head" + big + "tail");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"t.bin"});
}

TEST(AtomicFile, TargetKeepsOldContentWhileTheNewIsWritten) {
  ScratchDir dir;
  write_text_atomically(dir / "t.txt", "old");
  bool checked = false;
  write_file_atomically(dir / "t.txt", [&](std::ostream& out) {
    out << std::string(1 << 20, 'n');
    out.flush();
    // Mid-write: the target is untouched; the new bytes are in one temporary beside it.
    EXPECT_EQ(read_all(dir / "t.txt"), "old");
    const auto names = dir.listing();
    ASSERT_EQ(names.size(), 2u);
    EXPECT_EQ(names[0].rfind(".ryushi-", 0), 0u) << names[0];
    EXPECT_EQ(test::fs::file_size(dir / names[0]), 1u << 20);
    checked = true;
  });
  EXPECT_TRUE(checked);
  EXPECT_EQ(read_all(dir / "t.txt"), std::string(1 << 20, 'n'));
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"t.txt"});
}

TEST(AtomicFile, TheTemporaryNameDoesNotLimitTheTargetName) {
  ScratchDir dir;
  const std::string longest(255, 'n');  // NAME_MAX on Linux file systems
  write_text_atomically(dir / longest, "x");
  EXPECT_EQ(read_all(dir / longest), "x");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{longest});
}

TEST(AtomicFile, ThrowingWriterKeepsOldFileAndRemovesTemporary) {
  ScratchDir dir;
  write_text_atomically(dir / "t.txt", "old content\n");
  EXPECT_THROW(write_file_atomically(dir / "t.txt",
                                     [](std::ostream& out) {
                                       out << "half a li";
                                       throw InputError("interrupted");
                                     }),
               InputError);  // a ryushi error propagates as it is
  EXPECT_EQ(read_all(dir / "t.txt"), "old content\n");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"t.txt"});

  const std::string msg = error_of([&] {
    write_file_atomically(dir / "t.txt", [](std::ostream&) { throw std::bad_alloc(); });
  });
  EXPECT_NE(msg.find((dir / "t.txt").string()), std::string::npos) << msg;
  EXPECT_EQ(read_all(dir / "t.txt"), "old content\n");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"t.txt"});
}

TEST(AtomicFile, FailedStreamIsAnErrorAndKeepsOldFile) {
  ScratchDir dir;
  write_text_atomically(dir / "t.txt", "old");
  // What a full disk looks like to the writer: the stream goes bad.
  const std::string msg = error_of([&] {
    write_file_atomically(dir / "t.txt", [](std::ostream& out) {
      out << "partial";
      out.setstate(std::ios::badbit);
    });
  });
  EXPECT_NE(msg.find("t.txt"), std::string::npos) << msg;
  EXPECT_NE(msg.find("write failed"), std::string::npos) << msg;
  EXPECT_EQ(read_all(dir / "t.txt"), "old");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"t.txt"});
}

TEST(AtomicFile, MissingDirectoryIsAnErrorNamingThePath) {
  ScratchDir dir;
  const auto target = dir / "no_such_dir" / "t.txt";
  const std::string msg = error_of([&] { write_text_atomically(target, "x"); });
  EXPECT_NE(msg.find(target.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  EXPECT_TRUE(dir.listing().empty());
}

TEST(AtomicFile, FailedRenameIsAnErrorAndRemovesTemporary) {
  ScratchDir dir;
  test::fs::create_directory(dir / "occupied");  // a directory cannot be replaced by a file
  const std::string msg = error_of([&] { write_text_atomically(dir / "occupied", "x"); });
  EXPECT_NE(msg.find("occupied"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rename"), std::string::npos) << msg;
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"occupied"});
}

TEST(AtomicFile, FsyncOptionWritesTheSameContent) {
  ScratchDir dir;
  write_text_atomically(dir / "s.txt", "durable", {.fsync = true});
  EXPECT_EQ(read_all(dir / "s.txt"), "durable");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"s.txt"});
}

}  // namespace
}  // namespace ryushi::io

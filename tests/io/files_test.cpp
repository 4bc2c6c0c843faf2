// Files in and out: what is not a regular file is refused without waiting, messages that quote
// input are printable, and signals the program handles itself are left to it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include "sandfall/io.h"
#include "temp_dir.h"

namespace sandfall::io {
namespace {

using sandfall::test::TempDir;

TEST(ReadFile, ANamedPipeIsRefusedWithoutWaitingForAWriter) {
  TempDir dir;
  const std::string fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    ReadFile(fifo, 1 << 20);
    ADD_FAILURE() << "read a pipe";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), fifo + ": not a regular file");
    EXPECT_EQ(e.kind, Error::Kind::kInput);
  }
  ::unlink(fifo.c_str());
}

TEST(Printable, SpellsOutWhatATerminalWouldActOn) {
  EXPECT_EQ(Printable("plain \"text\" 123"), "plain \"text\" 123");
  EXPECT_EQ(Printable(std::string("a\0b", 3)), "a\\0b");
  EXPECT_EQ(Printable("\x1b[31mred\r\n\t\x7f"), "\\x1b[31mred\\r\\n\\t\\x7f");
  EXPECT_EQ(Printable("caf\xc3\xa9 \xe2\x82\xac"), "caf\xc3\xa9 \xe2\x82\xac") << "UTF-8 stays";
  EXPECT_EQ(Printable("\x9b"
                      "2J \xc2\x9b \xe2\x80\xae"),
            "\\x9b2J \\u009b \\u202e")
      << "a stray byte, a C1 control, a right-to-left override";
  EXPECT_EQ(Printable("\xc0\xaf \xed\xa0\x80"), "\\xc0\\xaf \\xed\\xa0\\x80") << "not UTF-8";
  EXPECT_EQ(Printable(Printable("\x1b")), Printable("\x1b")) << "twice is once";
}

TEST(Error, QuotesInputPrintably) {
  const Error e(Error::Kind::kInput, std::string("f.toml:3: unknown \"\x1b[2J\0x\"", 26));
  EXPECT_EQ(std::string(e.what()), "f.toml:3: unknown \"\\x1b[2J\\0x\"");
}

void Handler(int) {}

TEST(RemoveTemporariesOnSignals, LeavesASignalTheProgramHandlesAlone) {
  struct sigaction mine {
  }, old{}, now{};
  mine.sa_handler = Handler;
  ::sigemptyset(&mine.sa_mask);
  ASSERT_EQ(::sigaction(SIGHUP, &mine, &old), 0);
  RemoveTemporariesOnSignals({SIGHUP});
  ::sigaction(SIGHUP, &old, &now);
  EXPECT_EQ(now.sa_handler, &Handler) << "a window that closes on SIGHUP still does";
}

}  // namespace
}  // namespace sandfall::io

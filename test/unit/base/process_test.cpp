#include "rvio/process/process.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace {

namespace fs = std::filesystem;
using rvio::process::Child;
using rvio::process::Output;
using rvio::process::runProcess;
using rvio::process::spawn;

const fs::path kTmp = fs::path(RVIO_TEST_TMP_DIR) / "process";

std::string readFile(const fs::path& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

// Polls until the child ends; fails the test after 10 s.
int pollUntilDone(Child& c) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    if (const auto code = c.poll()) return *code;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ADD_FAILURE() << "child " << c.pid() << " still running after 10 s";
  return -1;
}

TEST(Process, ExitCodeIsTheProgramsStatus) {
  EXPECT_EQ(runProcess({"true"}).exit_code, 0);
  EXPECT_EQ(runProcess({"false"}).exit_code, 1);
  EXPECT_EQ(runProcess({"sh", "-c", "exit 42"}).exit_code, 42);
}

TEST(Process, SignalIsReported128PlusN) {
  EXPECT_EQ(runProcess({"sh", "-c", "kill -KILL $$"}).exit_code, 128 + SIGKILL);
  Child c = spawn({"sleep", "30"});
  EXPECT_FALSE(c.poll().has_value());  // still running
  c.kill();
  EXPECT_EQ(c.wait(), 128 + SIGTERM);
  EXPECT_EQ(c.poll().value_or(-1), 128 + SIGTERM);  // reaped once, remembered
}

TEST(Process, CapturesStdoutAndStderrInOrder) {
  const auto r = runProcess({"sh", "-c", "echo out; echo err >&2; echo out2"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, "out\nerr\nout2\n");
}

TEST(Process, PollDrainsACapturedChildSoItNeverBlocksOnAFullPipe) {
  // 1 MB: far more than a pipe holds (64 KiB), so the child ends only if poll() reads
  Child c = spawn({"head", "-c", "1000000", "/dev/zero"}, {Output::capture(), ""});
  EXPECT_EQ(pollUntilDone(c), 0);
  EXPECT_EQ(c.output().size(), 1000000u);
}

TEST(Process, OutputToALogFile) {
  fs::create_directories(kTmp);
  const fs::path log = kTmp / "child.log";
  std::ofstream(log) << "an older, longer log that must not survive\n";
  Child c = spawn({"sh", "-c", "echo to-out; echo to-err >&2; exit 3"}, {Output::toFile(log), ""});
  EXPECT_EQ(pollUntilDone(c), 3);
  EXPECT_EQ(readFile(log), "to-out\nto-err\n");  // truncated, then both streams
  EXPECT_TRUE(c.output().empty());

  try {
    spawn({"true"}, {Output::toFile((kTmp / "no_such_folder" / "x.log").string()), ""});
    ADD_FAILURE() << "no error for a log file that cannot be written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder/x.log cannot be written"),
              std::string::npos) << e.what();
  }
}

TEST(Process, MissingProgramIsAClearError) {
  try {
    runProcess({"rvio-no-such-program", "x"});
    ADD_FAILURE() << "no error for a missing program";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot start rvio-no-such-program: No such file or directory");
  }
  EXPECT_THROW(runProcess({}), std::invalid_argument);
}

TEST(Process, ArgumentsPassUnchanged) {
  // each would be split, expanded or run by a shell
  const std::vector<std::string> args = {"two words", "\"double\"", "'single'", "$HOME", "*",
                                         "; echo no", "back\\slash", "", "$(id)"};
  std::vector<std::string> argv = {"printf", "[%s]\n"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::string expected;
  for (const std::string& a : args) expected += "[" + a + "]\n";
  const auto r = runProcess(argv);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, expected);
}

TEST(Process, WorkingFolder) {
  fs::create_directories(kTmp / "cwd");
  const auto r = runProcess({"pwd", "-P"}, (kTmp / "cwd").string());
  EXPECT_EQ(r.output, fs::canonical(kTmp / "cwd").string() + "\n");
  try {
    runProcess({"pwd"}, (kTmp / "nowhere").string());
    ADD_FAILURE() << "no error for a missing working folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no such working folder"), std::string::npos) << e.what();
  }
}

TEST(Process, StdinIsEmpty) {
  const auto r = runProcess({"cat"});  // would wait for the terminal if stdin were inherited
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, "");
}

TEST(Process, DroppingARunningChildKillsAndReapsIt) {
  pid_t pid = -1;
  {
    Child c = spawn({"sleep", "30"});
    pid = c.pid();
    Child moved = std::move(c);  // the handle moves; the child stays one
    EXPECT_EQ(moved.pid(), pid);
  }
  EXPECT_NE(::kill(pid, 0), 0);  // gone, not a zombie
  EXPECT_EQ(errno, ESRCH);
}

}  // namespace

#include "common/process.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "common/test_dir.h"
#include "common/text_file.h"

namespace qmap::tool {
namespace {

namespace fs = std::filesystem;

using testing::scratch_dir;

RunResult sh(const std::string& script, RunOptions options = {}) {
  return run_program({"/bin/sh", "-c", script}, options);
}

TEST(RunProgram, ExitCodeAndBothStreamsInTheirFiles) {
  const fs::path d = scratch_dir();
  RunOptions o;
  o.stdout_file = d / "out.txt";
  o.stderr_file = d / "err.txt";
  const RunResult r = sh("echo to-out; echo to-err >&2; exit 3", o);
  EXPECT_TRUE(r.started) << r.error;
  EXPECT_TRUE(r.exited);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.status_code(), 3);
  EXPECT_EQ(r.status(), "exit 3");
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(read_text(d / "out.txt"), "to-out\n");
  EXPECT_EQ(read_text(d / "err.txt"), "to-err\n");
  EXPECT_TRUE(sh("exit 0").ok());
}

TEST(RunProgram, OneFileForBothStreamsKeepsTheirOrder) {
  const fs::path d = scratch_dir();
  RunOptions o;
  o.stdout_file = o.stderr_file = d / "log";
  ASSERT_TRUE(sh("printf a; printf b >&2; printf c; printf d >&2", o).ok());
  EXPECT_EQ(read_text(d / "log"), "abcd");
}

TEST(RunProgram, OutputFilesAreEmptiedOrAppendedTo) {
  const fs::path d = scratch_dir();
  std::string error;
  ASSERT_TRUE(write_file(d / "log", "old\n", error)) << error;
  RunOptions o;
  o.stdout_file = d / "log";
  ASSERT_TRUE(sh("echo new", o).ok());
  EXPECT_EQ(read_text(d / "log"), "new\n");
  o.append = true;
  ASSERT_TRUE(sh("echo more", o).ok());
  EXPECT_EQ(read_text(d / "log"), "new\nmore\n");
}

TEST(RunProgram, ArgumentsReachTheProgramUnchanged) {
  const fs::path d = scratch_dir();
  RunOptions o;
  o.stdout_file = d / "out";
  ASSERT_TRUE(
      run_program({"/bin/sh", "-c", "printf '[%s]' \"$@\"", "sh", "a b", "'$HOME'", "", "*"}, o)
          .ok());
  EXPECT_EQ(read_text(d / "out"), "[a b]['$HOME'][][*]");
}

TEST(RunProgram, RunsInTheDirectoryGivenWithStdinEmpty) {
  const fs::path d = scratch_dir();
  RunOptions o;
  o.cwd = d;
  o.stdout_file = d / "out";
  o.timeout_seconds = 20;  // cat on an inherited terminal would wait
  const RunResult r = sh("pwd; cat; echo end", o);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(read_text(d / "out"), fs::canonical(d).string() + "\nend\n");
}

TEST(RunProgram, EnvironmentChangesReachOnlyTheProgram) {
  const fs::path d = scratch_dir();
  ::setenv("QMAP_TOOL_TEST_KEPT", "kept", 1);
  ::setenv("QMAP_TOOL_TEST_CHANGED", "old", 1);
  RunOptions o;
  o.stdout_file = d / "out";
  o.environment = {"QMAP_TOOL_TEST_CHANGED=new", "QMAP_TOOL_TEST_ADDED=", "QMAP_TOOL_TEST_B=x=y"};
  ASSERT_TRUE(
      sh("echo \"$QMAP_TOOL_TEST_KEPT $QMAP_TOOL_TEST_CHANGED [${QMAP_TOOL_TEST_ADDED-unset}]"
         " $QMAP_TOOL_TEST_B\"",
         o)
          .ok());
  EXPECT_EQ(read_text(d / "out"), "kept new [] x=y\n");
  EXPECT_STREQ(std::getenv("QMAP_TOOL_TEST_CHANGED"), "old");  // this process's is unchanged
  EXPECT_EQ(std::getenv("QMAP_TOOL_TEST_ADDED"), nullptr);
  o.environment.clear();
  ASSERT_TRUE(sh("echo \"$QMAP_TOOL_TEST_CHANGED\"", o).ok());
  EXPECT_EQ(read_text(d / "out"), "old\n");
  ::unsetenv("QMAP_TOOL_TEST_KEPT");
  ::unsetenv("QMAP_TOOL_TEST_CHANGED");
}

TEST(RunProgram, AMissingProgramDoesNotStart) {
  const RunResult r = run_program({"/no/such/program", "x"});
  EXPECT_FALSE(r.started);
  EXPECT_FALSE(r.exited);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status_code(), -1);
  EXPECT_EQ(r.error, "/no/such/program: cannot run (No such file or directory)");
  EXPECT_EQ(r.status(), "could not start (" + r.error + ")");
  EXPECT_FALSE(run_program({}).started);
  EXPECT_EQ(run_program({}).error, "nothing to run");
}

TEST(RunProgram, AFileThatIsNotExecutableDoesNotStart) {
  const fs::path d = scratch_dir();
  std::string error;
  ASSERT_TRUE(write_file(d / "script", "#!/bin/sh\nexit 0\n", error));
  const RunResult r = run_program({(d / "script").string()});
  EXPECT_FALSE(r.started);
  EXPECT_NE(r.error.find("script: cannot run (Permission denied)"), std::string::npos) << r.error;
  fs::permissions(d / "script", fs::perms::owner_all);
  EXPECT_TRUE(run_program({(d / "script").string()}).ok());
}

TEST(RunProgram, AMissingDirectoryOrUnwritableLogStopsTheRun) {
  const fs::path d = scratch_dir();
  RunOptions o;
  o.cwd = d / "nope";
  RunResult r = sh("exit 0", o);
  EXPECT_FALSE(r.started);
  EXPECT_EQ(r.error,
            (d / "nope").string() + ": cannot run /bin/sh in it (No such file or directory)");
  RunOptions log;
  log.stdout_file = d / "no/such/dir/log";
  r = sh("exit 0", log);
  EXPECT_FALSE(r.started);
  EXPECT_EQ(r.error, log.stdout_file + ": cannot write log (No such file or directory)");
}

TEST(RunProgram, ASignalEndsTheRun) {
  const RunResult r = sh("kill -TERM $$");
  EXPECT_TRUE(r.started);
  EXPECT_FALSE(r.exited);
  EXPECT_EQ(r.signal, 15);
  EXPECT_EQ(r.status_code(), 128 + 15);
  EXPECT_EQ(r.status(), "signal 15 (Terminated)");
}

TEST(RunProgram, TheTimeoutKillsTheProgramAndWhatItStarted) {
  const fs::path d = scratch_dir();
  RunOptions o;
  o.timeout_seconds = 0.3;
  o.poll_seconds = 0.02;
  const std::string late = (d / "late").string();
  const RunResult r = sh("(sleep 1; echo late > '" + late + "') & sleep 10", o);
  EXPECT_TRUE(r.started);
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.exited);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status_code(), -1);
  EXPECT_GE(r.seconds, 0.3);
  EXPECT_LT(r.seconds, 5.0);
  EXPECT_EQ(r.status().rfind("timed out after ", 0), 0u) << r.status();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_FALSE(fs::exists(late)) << "the background child survived the timeout";
}

TEST(RunProgram, WithinItsTimeAProgramEndsNormally) {
  RunOptions o;
  o.timeout_seconds = 20;
  const RunResult r = sh("sleep 0.1; exit 4", o);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.status(), "exit 4");
  EXPECT_GE(r.seconds, 0.1);
}

TEST(RunProgram, PollIsCalledWhileItRuns) {
  int calls = 0;
  RunOptions o;
  o.poll = [&calls] { ++calls; };
  o.poll_seconds = 0.02;
  ASSERT_TRUE(sh("sleep 0.3", o).ok());
  EXPECT_GE(calls, 5);
  calls = 0;
  o.poll_seconds = 0.05;
  ASSERT_TRUE(sh("sleep 0.3", o).ok());
  EXPECT_GE(calls, 2);
  EXPECT_LE(calls, 8);
}

TEST(FindOnPath, FindsOnlyExecutableFiles) {
  const fs::path d = scratch_dir();
  std::string error;
  ASSERT_TRUE(write_file(d / "tool", "#!/bin/sh\n", error));
  ASSERT_TRUE(write_file(d / "plain", "", error));
  fs::permissions(d / "tool", fs::perms::owner_all);
  fs::create_directories(d / "dir");
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", ("/no/such/dir::" + d.string()).c_str(), 1);
  const std::string tool = find_on_path("tool"), plain = find_on_path("plain"),
                    dir = find_on_path("dir"), none = find_on_path("none");
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(tool, (d / "tool").string());
  EXPECT_EQ(plain, "");
  EXPECT_EQ(dir, "");
  EXPECT_EQ(none, "");
  EXPECT_EQ(find_on_path("sh").empty(), false);
}

TEST(SelfDirectory, HoldsThisTestProgram) {
  const std::string d = self_directory();
  ASSERT_FALSE(d.empty());
  EXPECT_TRUE(fs::exists(fs::path(d) / "qmap_tool_common_tests")) << d;
}

}  // namespace
}  // namespace qmap::tool

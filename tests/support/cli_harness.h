// What the tests that drive the `tiltwing` binary share: running it with its stderr captured, reading
// files back, listing an output folder, and a fresh scratch folder per test case.
#pragma once

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace tiltwing {
namespace test {

// how a run of the binary ended: its exit code (-1 when it did not exit normally) and its stderr
struct CliResult {
  int code;
  std::string err;
};

// a whole file as bytes, "" when it cannot be read: logs, CSVs and fuzz inputs are compared exactly
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// whether anything (file or folder) is at `path`, for the checks that a failed run left no output
inline bool fileExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// every regular file under `dir`, relative to it (none if it does not exist): an output folder's
// exact contents, compared against the files a run must leave
inline std::set<std::string> filesUnder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::set<std::string> out;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), dir).string());
  }
  return out;
}

// whether any name is one of the binary's temporaries (holding ".tmp." or ".pending"): a run that
// ended, even by SIGINT, must leave none
inline bool anyTemporary(const std::set<std::string>& files) {
  for (const std::string& f : files) {
    if (f.find(".tmp.") != std::string::npos || f.find(".pending") != std::string::npos) return true;
  }
  return false;
}

// TempDir()/<prefix><test name>: one folder per test case, since ctest -j runs each case in its own
// process and cases must not clear each other's files
inline std::string testScratchPath(const std::string& prefix) {
  return ::testing::TempDir() + prefix + ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

// `dir` emptied (or created) and returned, so that a case never sees an earlier run's files
inline std::string freshDir(const std::string& dir) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

#ifdef TILTWING_BINARY  // handed only to the test targets that run the binary (tests/CMakeLists.txt)
// runs the binary through bash with `args` (shell words: quote paths with '...'), stdout discarded and
// stderr written to `log` and read back; `prefix` goes before the binary in the same shell (an
// environment assignment, or "ulimit -f 400; exec "), so limits and preloads reach the binary, not
// the test process.
// The command line is in double quotes: args and prefix must not hold ", $, ` or a backslash.
inline CliResult runTiltwing(const std::string& args, const std::string& log, const std::string& prefix = "") {
  const std::string cmd = prefix + "'" + TILTWING_BINARY + "' " + args + " >/dev/null 2>'" + log + "'";
  const int status = std::system(("bash -c \"" + cmd + "\"").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(log)};
}
#endif

}  // namespace test
}  // namespace tiltwing

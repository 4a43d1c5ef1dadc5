#pragma once
// Running the built followsim binary from a test, as a user would from a shell.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace followsim::test {

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `followsim ARGS` with `env` (assignments such as "A=1") before it and no standard input.
inline Result runFollowsim(const std::string& args, const std::string& env = "") {
  static int calls = 0;
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() /
      ("followsim_test_" + std::to_string(::getpid()) + "_" + std::to_string(++calls) + ".log");
  const std::string cmd =
      env + " " + FOLLOWSIM_BINARY + " " + args + " > " + log.string() + " 2>&1 < /dev/null";
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  std::filesystem::remove(log);
  return r;
}

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace followsim::test

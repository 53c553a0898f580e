#pragma once
// Running the bubbledem binary from a test, and fresh per-process temporary directories
// (ctest runs test cases in parallel processes).
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace cli_test {

struct Run {
  int code;
  std::string output;  // stdout and stderr together
};

// A shell command's exit status and output (stdout and stderr together).
inline Run run_shell(const std::string& cmd) {
  Run r{0, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) r.output.append(buf.data(), n);
  r.code = WEXITSTATUS(pclose(pipe));
  return r;
}

inline Run run_cli(const std::string& args) {
  return run_shell(std::string(BUBBLEDEM_BINARY) + " " + args + " 2>&1");
}

inline std::filesystem::path fresh_dir(const std::string& prefix, const std::string& name) {
  std::filesystem::path d = std::filesystem::temp_directory_path() /
                            (prefix + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace cli_test

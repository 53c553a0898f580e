#pragma once
#include <unistd.h>
// Shared by the render tests: running the bubbledem binary, and one captured polyhedron run
// (irregular-e released 200 um off axis: D, then it turns as an edge attaches) made once.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace render_test {

namespace fs = std::filesystem;

struct Cli {
  int code;
  std::string output;
};

inline Cli run_cli(const std::string& args) {
  const std::string cmd = std::string(BUBBLEDEM_BINARY) + " " + args + " 2>&1";
  Cli r{0, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) r.output.append(buf.data(), n);
  r.code = WEXITSTATUS(pclose(pipe));
  return r;
}

inline fs::path fresh_dir(const std::string& name) {
  // Per process: ctest runs test cases in parallel processes, each with its own fixtures.
  fs::path d = fs::temp_directory_path() /
               ("bubbledem_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// Made on first use; --vtk too, for the ParaView tests.
inline const fs::path& captured_run() {
  static const fs::path dir = [] {
    fs::path d = fresh_dir("captured_run");
    Cli r = run_cli("simulate --shape irregular-e --x0-um 200 --vtk --out " + d.string());
    if (r.code != 0) throw std::runtime_error("simulate failed:\n" + r.output);
    return d;
  }();
  return dir;
}

}  // namespace render_test

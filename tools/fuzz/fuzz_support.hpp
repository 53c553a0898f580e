#pragma once
// What the libFuzzer harnesses share (tools/fuzz.sh builds and runs them). Each harness feeds
// its input to a real reader; bubbledem::InputError is the expected answer to bad input, and
// anything else (another exception, a crash, a leak, a sanitizer report) is a finding.
#include <spdlog/spdlog.h>
#include <stdlib.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace fuzz {

// A directory of this process's own (on /dev/shm when there is one: files are written per
// execution), removed at exit.
inline const std::string& scratch_dir() {
  // Never destroyed: the exit handler below still needs it.
  static const std::string* dir = [] {
    std::string base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
    std::string tmpl = base + "/bubbledem_fuzz_XXXXXX";
    if (!::mkdtemp(tmpl.data())) std::abort();
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch_dir(), ec);
    });
    return new std::string(tmpl);
  }();
  return *dir;
}

inline std::string write_file(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) std::abort();
  return path;
}

// The input cut at every `sep` ("" parts kept), at most max_parts (the last takes the rest).
inline std::vector<std::string_view> split(std::string_view s, std::string_view sep,
                                           size_t max_parts) {
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < max_parts) {
    size_t at = s.find(sep);
    if (at == std::string_view::npos) break;
    parts.push_back(s.substr(0, at));
    s.remove_prefix(at + sep.size());
  }
  parts.push_back(s);
  return parts;
}

inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Called once by each harness's LLVMFuzzerInitialize: no log lines per execution.
inline void quiet() { spdlog::set_level(spdlog::level::off); }

}  // namespace fuzz

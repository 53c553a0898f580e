#include "render/video.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "bubbledem/error.hpp"

namespace bubbledem::render {
namespace {

// Runs a program with arguments (no shell), its output discarded; returns its exit status.
int run_program(const std::vector<std::string>& argv) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (!std::getenv("BUBBLEDEM_FFMPEG_VERBOSE")) {
      std::freopen("/dev/null", "w", stdout);
      std::freopen("/dev/null", "w", stderr);
    }
    ::execvp(args[0], args.data());
    std::_Exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

bool ffmpeg_available() { return run_program({"ffmpeg", "-version"}) == 0; }

void encode_video(const std::string& dir, double fps, const std::string& mp4) {
  if (!ffmpeg_available())
    throw InputError("--video needs the ffmpeg program, which is not installed "
                     "(Debian: apt-get install ffmpeg); nothing was written: install it, or drop --video "
                     "to write the PNG frames only");
  const int rc = run_program({"ffmpeg", "-y", "-loglevel", "error", "-framerate",
                              std::to_string(fps), "-i", dir + "/frame_%04d.png", "-c:v",
                              "libx264", "-pix_fmt", "yuv420p", "-vf",
                              "pad=ceil(iw/2)*2:ceil(ih/2)*2", mp4});
  if (rc != 0)
    throw InputError("ffmpeg failed (exit " + std::to_string(rc) + ") encoding " + mp4 +
                     "; rerun with BUBBLEDEM_FFMPEG_VERBOSE=1 to see its messages");
}

}  // namespace bubbledem::render

#pragma once
// Progress of a study on stderr: on a terminal one line redrawn in place (cases done of
// total, elapsed, estimated time left); otherwise one log line per finished case; or, given
// an observer, a call of it instead (cases done of total), serialised.
#include <chrono>
#include <functional>
#include <mutex>
#include <string>

namespace bubbledem::study {

class Progress {
 public:
  // `done_before`: cases finished by an earlier (resumed) run; they do not count for the ETA.
  Progress(int total, int done_before, bool terminal,
           std::function<void(int done, int total)> observer = {});
  void case_done(const std::string& what);  // thread-safe
  void finish();

 private:
  std::string status() const;
  int total_, done_before_, done_now_ = 0;
  bool terminal_;
  std::function<void(int, int)> observer_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

// A duration as m:ss, or h:mm:ss from an hour on (rounded to the second).
std::string clock_text(double seconds);

// True if stderr is a terminal (isatty).
bool stderr_is_terminal();

}  // namespace bubbledem::study

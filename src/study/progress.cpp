#include "bubbledem/study/progress.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>

namespace bubbledem::study {

std::string clock_text(double s) {
  long t = static_cast<long>(s + 0.5);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60)
                   : fmt::format("{}:{:02}", t / 60, t % 60);
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(int total, int done_before, bool terminal,
                   std::function<void(int, int)> observer)
    : total_(total), done_before_(done_before), terminal_(terminal),
      observer_(std::move(observer)), start_(std::chrono::steady_clock::now()) {
  if (observer_) {
    observer_(done_before_, total_);
    return;
  }
  if (done_before_ > 0)
    spdlog::info("resuming: {} of {} cases already done (journal)", done_before_, total_);
}

std::string Progress::status() const {
  double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  int done = done_before_ + done_now_, left = total_ - done;
  std::string eta = done_now_ > 0 ? clock_text(elapsed / done_now_ * left) : "?";
  return fmt::format("{}/{} cases ({:.0f}%), elapsed {}, left ~{}", done, total_,
                     total_ ? 100.0 * done / total_ : 100.0, clock_text(elapsed), eta);
}

void Progress::case_done(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_now_;
  if (observer_) {
    observer_(done_before_ + done_now_, total_);
  } else if (terminal_) {
    std::fprintf(stderr, "\r\033[K%s  [%s]", status().c_str(), what.c_str());
    std::fflush(stderr);
  } else {
    spdlog::info("{}: {}", status(), what);
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (terminal_ && !observer_) std::fprintf(stderr, "\n");
}

}  // namespace bubbledem::study

#include "bubbledem/base/task_pool.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace bubbledem {
namespace {

class Pool {
 public:
  explicit Pool(std::vector<Task>& tasks) : tasks_(tasks), started_(tasks.size(), false) {
    for (size_t i = 0; i < tasks.size(); ++i) started_[i] = tasks[i].done;
  }

  void worker() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      int i = -1;
      cv_.wait(lock, [&] { return (i = next_ready()) >= 0 || finished(); });
      if (i < 0) return;
      started_[i] = true;
      ++running_;
      lock.unlock();
      std::exception_ptr err;
      try {
        tasks_[i].run();
      } catch (...) {
        err = std::current_exception();
      }
      lock.lock();
      --running_;
      if (err && !error_) error_ = err;
      if (!err) tasks_[i].done = true;
      cv_.notify_all();
    }
  }

  void rethrow() {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  int next_ready() const {
    if (error_) return -1;
    for (size_t i = 0; i < tasks_.size(); ++i)
      if (!started_[i] && (!tasks_[i].after || tasks_[*tasks_[i].after].done))
        return static_cast<int>(i);
    return -1;
  }
  // Nothing left that could ever start: all started (or an error), and none running that
  // could unblock a waiting task.
  bool finished() const {
    if (error_) return true;
    for (size_t i = 0; i < tasks_.size(); ++i)
      if (!started_[i]) return running_ == 0 && next_ready() < 0;
    return true;
  }

  std::vector<Task>& tasks_;
  std::vector<bool> started_;
  int running_ = 0;
  std::exception_ptr error_;
  std::mutex mutex_;
  std::condition_variable cv_;
};

}  // namespace

void run_tasks(std::vector<Task>& tasks, int jobs) {
  Pool pool(tasks);
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back([&] { pool.worker(); });
  for (auto& t : threads) t.join();
  pool.rethrow();
}

int hardware_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace bubbledem

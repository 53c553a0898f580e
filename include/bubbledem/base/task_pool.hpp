#pragma once
// Runs independent tasks on N threads, each task optionally after one other. The results a
// task computes may depend only on its inputs and the task it follows, never on timing, so
// that output does not depend on the number of threads.
#include <functional>
#include <optional>
#include <vector>

namespace bubbledem {

struct Task {
  std::optional<int> after;  // index of the task that must finish first
  bool done = false;         // finished already (journaled by an earlier run)
  std::function<void()> run;
};

// Starts the lowest-index ready task whenever a thread is free. On the first exception no
// new task starts; running ones finish; then it is rethrown.
void run_tasks(std::vector<Task>& tasks, int jobs);

// The number of hardware threads (at least 1).
int hardware_jobs();

}  // namespace bubbledem

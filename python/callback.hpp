#pragma once
// A Python callable called from the library's work (progress reports), with the GIL taken for
// the call. An exception it raises is kept and thrown through the work as CallbackFailed,
// which stops it; the caller raises the Python exception again once the work has stopped.
#include <pybind11/pybind11.h>

#include <exception>
#include <memory>
#include <utility>

namespace bubbledem::python {

struct CallbackFailed : std::exception {};

class Callback {
 public:
  explicit Callback(pybind11::object target) : target_(std::move(target)) {}

  // Calls call(target) with the GIL held; a Python exception is kept and CallbackFailed thrown.
  template <class Call>
  void with_gil(Call&& call) {
    pybind11::gil_scoped_acquire gil;
    try {
      call(target_);
    } catch (pybind11::error_already_set& e) {
      error_ = std::make_shared<pybind11::error_already_set>(std::move(e));
      throw CallbackFailed{};
    }
  }
  template <class... Args>
  void operator()(Args&&... args) {
    with_gil([&](const pybind11::object& f) { f(std::forward<Args>(args)...); });
  }

  // Called with the GIL held: runs work() without it, then raises the callable's kept
  // exception if it stopped the work, and lets go of the callable.
  template <class Work>
  void run_without_gil(Work&& work) {
    try {
      pybind11::gil_scoped_release free;
      work();
    } catch (const CallbackFailed&) {
      throw pybind11::error_already_set(*error_);
    }
    target_ = pybind11::object();
  }

 private:
  pybind11::object target_;
  std::shared_ptr<pybind11::error_already_set> error_;
};

}  // namespace bubbledem::python

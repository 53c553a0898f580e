// bubbledem.study(): a study file run on all cores, with progress reported to Python.
#include <pybind11/stl.h>

#include <memory>

#include "bubbledem/base/task_pool.hpp"
#include "bubbledem/study/study_runner.hpp"
#include "python/bindings.hpp"
#include "python/callback.hpp"
#include "python/convert.hpp"
#include "python/docs.hpp"

namespace bubbledem::python {
namespace {

using namespace pybind11::literals;

// progress(done, total), or for an object with update() (a tqdm bar): its total set and
// advanced by the cases finished since the last call. Called from the worker threads, one
// call at a time (study::Progress serialises them).
struct ProgressRelay {
  Callback callback;
  int last = 0;

  void operator()(int done, int total) {
    callback.with_gil([&](const py::object& target) {
      if (py::hasattr(target, "update")) {
        if (!py::hasattr(target, "total") || !py::int_(total).equal(target.attr("total")))
          target.attr("total") = total;
        target.attr("update")(done - last);
      } else {
        target(done, total);
      }
      last = done;
    });
  }
};

py::dict study(const py::object& path, const py::object& out, int jobs, const py::object& progress) {
  study::RunSettings rs{path_of(out), jobs > 0 ? jobs : hardware_jobs(), false, {}, {}};
  auto relay = std::make_shared<ProgressRelay>(ProgressRelay{Callback(progress)});
  if (!progress.is_none()) rs.on_progress = [relay](int done, int total) { (*relay)(done, total); };
  const std::string file = path_of(path);
  study::RunTotals t;
  relay->callback.run_without_gil([&] {
    study::Study s = study::load_study(file);  // every check before anything is written
    t = study::run_study(s, rs);
  });
  return py::dict("cases"_a = t.cases, "resumed"_a = t.resumed, "trajectories"_a = t.trajectories,
                  "steps"_a = t.steps, "jobs"_a = rs.jobs, "failed"_a = t.failed);
}

}  // namespace

void bind_study(py::module_& m) {
  m.def("study", &study, "path"_a, "out"_a, py::kw_only(), "jobs"_a = 0,
        "progress"_a = py::none(), docs::study);
}

}  // namespace bubbledem::python

// The bubbledem Python module: thin, it converts the arguments and calls the library.
#include <pybind11/pybind11.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "python/docs.hpp"

PYBIND11_MODULE(bubbledem, m) {
  namespace bp = bubbledem::python;
  m.doc() = bp::docs::module;
  m.attr("__version__") = "0.1.0";
  // Log lines go to stderr, as the command line's do.
  if (!spdlog::get("bubbledem")) spdlog::set_default_logger(spdlog::stderr_color_mt("bubbledem"));
  bp::register_errors(m);
  bp::bind_run(m);
  bp::bind_config(m);
  bp::bind_critical(m);
  bp::bind_study(m);
  bp::bind_swarm(m);
  bp::bind_efficiency(m);
}

// _seahold: the compiled half of the seahold Python package (python/seahold/__init__.py wraps it):
// the module, the mapping of seahold's errors to Python exceptions, conversions and scenarios.
#include <cstring>
#include <exception>
#include "bindings.hpp"
#include "seahold/core/error.hpp"
#include "seahold/io/atomic_file.hpp"

namespace seahold::python {

py::array_t<double> matrixArray(const std::vector<double>& values, std::size_t cols) {
  const std::size_t rows = cols ? values.size() / cols : 0;
  py::array_t<double> a({rows, cols});
  if (!values.empty()) std::memcpy(a.mutable_data(), values.data(), rows * cols * sizeof(double));
  return a;
}

py::object parseJson(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

void defineErrors(py::module_& m) {
  // seahold.InputError: bad input (scenario key, value, file). A ValueError, so that generic
  // handlers catch it; carries the file, key, value and expectation as attributes.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "Bad input: a scenario key, value or file that seahold refuses. str(e) names the file, the key, the "
      "value and what was expected; the attributes file, key, value and expected hold them separately.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      err.attr("file") = e.file();
      err.attr("key") = e.key();
      err.attr("value") = e.value();
      err.attr("expected") = e.expected();
      PyErr_SetObject(input_error.ptr(), err.ptr());
    } catch (const io::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
}

}  // namespace seahold::python

namespace seahold::python {

ScenarioHandle loadScenarioHandle(io::ScenarioRequest request) {
  io::Scenario sc = io::loadScenario(request);
  return {std::move(request), std::move(sc)};
}

ScenarioHandle resolveScenario(const py::object& scenario_or_preset, const std::vector<std::string>& sets) {
  if (py::isinstance<py::str>(scenario_or_preset)) {
    io::ScenarioRequest req;
    req.preset = scenario_or_preset.cast<std::string>();
    req.sets = sets;
    return loadScenarioHandle(std::move(req));
  }
  if (!py::isinstance<ScenarioHandle>(scenario_or_preset))
    throw InputError("", "scenario", std::string(py::str(py::type::of(scenario_or_preset)).cast<std::string>()),
                     "a seahold.Scenario or a preset name");
  const auto& h = scenario_or_preset.cast<const ScenarioHandle&>();
  if (sets.empty()) return h;
  io::ScenarioRequest req = h.request;
  req.sets.insert(req.sets.end(), sets.begin(), sets.end());
  return loadScenarioHandle(std::move(req));
}

void defineScenario(py::module_& m) {
  m.def("presets", &io::listPresets,
        "The built-in scenarios (data/scenarios) as a list of (name, description), as `seahold presets` prints them.");

  m.def(
      "_load_scenario",
      [](std::optional<std::string> preset, std::optional<std::string> path, std::vector<std::string> sets) {
        io::ScenarioRequest req;
        if (path) req.file = *path;
        else if (preset) req.preset = *preset;
        else throw InputError("", "scenario", "", "a preset name or a scenario file (path=...)");
        req.sets = std::move(sets);
        return loadScenarioHandle(std::move(req));
      },
      py::arg("preset") = py::none(), py::arg("path") = py::none(), py::arg("sets") = std::vector<std::string>{},
      "Loads a scenario from a preset or a file with key=value overrides (strings, as `--set` takes them); "
      "validated as the CLI does, raising InputError naming the key.");

  py::class_<ScenarioHandle>(m, "Scenario",
                             "A fully resolved, validated scenario (the layers defaults.yaml <- preset <- file <- "
                             "set). Made by seahold.load_scenario().")
      .def_property_readonly("name", [](const ScenarioHandle& h) { return h.scenario.name; }, "The scenario's name.")
      .def_property_readonly("description", [](const ScenarioHandle& h) { return h.scenario.description; },
                             "One line describing the scenario.")
      .def_property_readonly("duration", [](const ScenarioHandle& h) { return h.scenario.duration; },
                             "Simulated duration, s.")
      .def_property_readonly("Ts", [](const ScenarioHandle& h) { return h.scenario.control.Ts; },
                             "The control period T_s, s.")
      .def_property_readonly("scheme", [](const ScenarioHandle& h) { return io::toString(h.scenario.control.scheme); },
                             "The control law's name (control.scheme).")
      .def_property_readonly("Kp", [](const ScenarioHandle& h) { return Eigen::Matrix<double, 6, 1>(h.scenario.control.Kp); },
                             "Proportional gains (control.Kp), a 6-vector.")
      .def_property_readonly("Kd", [](const ScenarioHandle& h) { return Eigen::Matrix<double, 6, 1>(h.scenario.control.Kd); },
                             "Derivative gains (control.Kd), a 6-vector, s.")
      .def_property_readonly("Ki", [](const ScenarioHandle& h) { return Eigen::Matrix<double, 6, 1>(h.scenario.control.Ki); },
                             "Integral gains (control.Ki), a 6-vector, 1/s.")
      .def_property_readonly("current", [](const ScenarioHandle& h) { return Eigen::Vector3d(h.scenario.current_W); },
                             "The sea current in the Earth frame, m/s.")
      .def_property_readonly("eta0", [](const ScenarioHandle& h) { return Eigen::Matrix<double, 6, 1>(h.scenario.eta0); },
                             "The station (initial pose): x y z (m), roll pitch yaw (rad).")
      .def_property_readonly("sets", [](const ScenarioHandle& h) { return h.request.sets; },
                             "The key=value overrides it was loaded with.")
      .def_property_readonly("yaml", [](const ScenarioHandle& h) { return h.scenario.resolved_yaml; },
                             "The fully merged scenario as YAML (what a run folder's scenario.yaml holds).")
      .def("__repr__", [](const ScenarioHandle& h) { return "<seahold.Scenario '" + h.scenario.name + "'>"; });
}

}  // namespace seahold::python

PYBIND11_MODULE(_seahold, m) {
  using namespace seahold::python;
  m.doc() = "seahold's C++ core: scenarios, closed-loop runs, Python control laws, sweeps and geometry";
  defineErrors(m);
  defineScenario(m);
  defineLaw(m);
  defineRun(m);
  defineSweep(m);
  defineVision(m);
  defineSimulation(m);
}

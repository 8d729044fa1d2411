#pragma once
// The pieces of the seahold Python module (_seahold), one function per topic, and the
// conversions they share. Every function and class carries a docstring.
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "seahold/io/scenario.hpp"

namespace seahold::python {

namespace py = pybind11;

/// A loaded scenario and the request that made it (so that run(scenario, set=...) can add to it).
struct ScenarioHandle {
  io::ScenarioRequest request;
  io::Scenario scenario;
};

/// Loads (validated exactly as the CLI does; InputError names the key).
ScenarioHandle loadScenarioHandle(io::ScenarioRequest request);

/// A Scenario object, or a preset name (str), plus extra key=value overrides.
ScenarioHandle resolveScenario(const py::object& scenario_or_preset, const std::vector<std::string>& sets);

/// A numpy array of shape (rows, cols) that copies the row-major values.
py::array_t<double> matrixArray(const std::vector<double>& values, std::size_t cols);

/// Python's json.loads of a JSON text.
py::object parseJson(const std::string& text);

void defineErrors(py::module_& m);
void defineScenario(py::module_& m);
void defineLaw(py::module_& m);
void defineRun(py::module_& m);
void defineSweep(py::module_& m);
void defineVision(py::module_& m);
void defineSimulation(py::module_& m);

}  // namespace seahold::python

#include "seahold/sim/laws/law.hpp"

namespace seahold::python {

/// A Python callable as the loop's control law (sim::ControlLaw), called once per control period
/// with a seahold.Observation. `input` is "decomposed" (H and Tsai's decomposition), "homography"
/// (H and the features) or "state" (the true position error and velocity, no image). The entry
/// borrows `law`: the caller keeps it alive while the run lasts. Precondition: the GIL is held
/// when the entry is made; the law takes the GIL itself when called.
sim::LawEntry pythonLawEntry(py::handle law, const std::string& input);

}  // namespace seahold::python

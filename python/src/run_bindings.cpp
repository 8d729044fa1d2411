// seahold.run() (one closed-loop run into numpy arrays, with the built-in law or a Python one) and
// seahold.sweep() (a grid of variants in parallel); the GIL is released while C++ runs.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <optional>
#include "bindings.hpp"
#include "seahold/core/error.hpp"
#include "seahold/experiments/sweep.hpp"
#include "seahold/sim/run.hpp"
#include "seahold/sim/timeseries.hpp"

namespace seahold::python {

namespace {

namespace fs = std::filesystem;

struct RunResult {
  py::dict summary;
  py::dict timeseries;
  py::array_t<double> features;
  std::optional<std::string> out;
};

/// The folder of out=: created when absent; an existing one must be an empty folder (a run folder
/// never mixes two runs) and not a symbolic link.
fs::path claimOutFolder(const std::string& out) {
  const fs::path dir(out);
  std::error_code ec;
  if (fs::is_symlink(dir, ec)) throw InputError("", "out", out, "a folder, not a symbolic link");
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec) || !fs::is_empty(dir, ec))
      throw InputError("", "out", out, "a new or empty folder (a run folder holds one run)");
  } else if (!fs::create_directories(dir, ec) || ec) {
    throw InputError("", "out", out, "a folder that can be created (" + ec.message() + ")");
  }
  return dir;
}

RunResult runOnce(const py::object& scenario, const std::vector<std::string>& sets, const std::optional<std::string>& out,
                  const py::object& law, const std::string& law_input) {
  const ScenarioHandle h = resolveScenario(scenario, sets);
  std::optional<sim::LawEntry> entry;
  if (!law.is_none()) entry = pythonLawEntry(law, law_input);

  const std::size_t ncols = sim::timeseriesColumns().size();
  const std::size_t fcols = sim::featuresColumns().size();
  std::vector<double> ts, feats, row(ncols);
  sim::RunOptions opt;
  opt.law = entry ? &*entry : nullptr;
  opt.on_row = [&](const sim::TimeseriesRow& r, const sim::Correspondences& obs) {
    sim::timeseriesValues(r, row);
    ts.insert(ts.end(), row.begin(), row.end());
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const auto f = sim::featuresValues(r.t_s, obs, i);
      feats.insert(feats.end(), f.begin(), f.end());
    }
  };
  if (out) opt.out_dir = claimOutFolder(*out);
  // Ctrl-C while C++ runs: checked about once a simulated second; the run stops cleanly
  // (status interrupted, its files complete) and KeyboardInterrupt is raised.
  std::atomic<bool> stop{false};
  bool interrupted = false;
  opt.stop = &stop;
  opt.progress = [&](double, double) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      interrupted = true;
      stop = true;
    }
  };
  sim::Outcome o;
  {
    py::gil_scoped_release release;
    o = sim::runScenario(h.scenario, opt);
  }
  if (interrupted) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }

  RunResult r;
  r.summary = parseJson(sim::summaryJson(o, h.scenario.name));
  const std::size_t n = ts.size() / ncols;
  const auto& names = sim::timeseriesColumns();
  for (std::size_t c = 0; c < ncols; ++c) {
    py::array_t<double> a(static_cast<py::ssize_t>(n));
    double* d = a.mutable_data();
    for (std::size_t k = 0; k < n; ++k) d[k] = ts[k * ncols + c];
    r.timeseries[py::str(names[c])] = a;
  }
  r.features = matrixArray(feats, fcols);
  r.out = out;
  return r;
}

}  // namespace

void defineRun(py::module_& m) {
  py::class_<RunResult>(m, "Result", "The outcome and records of one closed-loop run (seahold.run).")
      .def_readonly("summary", &RunResult::summary,
                    "The figures of merit: a dict with the keys of summary.json (status, stop_reason, on_station, "
                    "settling_time_s, final errors, max_excursion_m, limit_cycle_m, min_features, steps, ...).")
      .def_readonly("timeseries", &RunResult::timeseries,
                    "One numpy array per column of timeseries.csv (same names, one entry per control period).")
      .def_readonly("features", &RunResult::features,
                    "features.csv as an array, one row per period and feature, columns feature_columns.")
      .def_property_readonly_static("feature_columns", [](py::object) { return sim::featuresColumns(); },
                                    "The column names of features (those of features.csv).")
      .def_property_readonly("status", [](const RunResult& r) { return r.summary["status"]; },
                             "summary['status']: held, oscillating, undecided, lost, diverged, interrupted or error.")
      .def_readonly("out", &RunResult::out, "The run folder written, or None.")
      .def("__repr__", [](const RunResult& r) {
        return "<seahold.Result " + py::str(r.summary["status"]).cast<std::string>() + ": " +
               py::str(r.summary["stop_reason"]).cast<std::string>() + ">";
      });

  m.def("_run", &runOnce, py::arg("scenario"), py::arg("sets") = std::vector<std::string>{},
        py::arg("out") = py::none(), py::arg("law") = py::none(), py::arg("law_input") = "decomposed",
        "Runs a scenario (a Scenario or a preset name, plus key=value overrides) to its end; the GIL is released "
        "while C++ runs. law: a callable law(observation) -> [u v w r] or dict(demand=..., e=..., integral=...) "
        "replacing the scenario's law; one that raises stops the run with status 'error'.");

  m.def("timeseries_columns", &sim::timeseriesColumns, "The column names of timeseries.csv, in file order.");
}

}  // namespace seahold::python

namespace seahold::python {

namespace {

/// The value of a results.csv cell: strings keep their text (quotes removed), empty cells are NaN.
double numberCell(const std::string& cell) { return cell.empty() ? NAN : std::stod(cell); }

std::string unquote(const std::string& cell) {
  return cell.size() >= 2 && cell.front() == '"' && cell.back() == '"' ? cell.substr(1, cell.size() - 2) : cell;
}

py::dict sweep(const py::object& scenario, const std::vector<std::string>& sets, const py::dict& grid, int jobs) {
  const ScenarioHandle h = resolveScenario(scenario, sets);
  experiments::SweepSpec spec;
  spec.base = h.request;
  if (jobs < 1 || jobs > 256) throw InputError("", "jobs", std::to_string(jobs), "1 to 256 parallel runs");
  spec.jobs = jobs;
  for (const auto& [key, values] : grid) {
    const std::string k = py::str(key).cast<std::string>();
    if (py::isinstance<py::str>(values)) {
      spec.axes.push_back(experiments::parseGridAxis(k + "=" + values.cast<std::string>()));
    } else {
      experiments::GridAxis axis{k, {}};
      for (const auto& v : values) axis.values.push_back(v.cast<double>());
      if (axis.values.empty()) throw InputError("--grid", k, "", "at least one value");
      for (double v : axis.values)
        if (!std::isfinite(v)) throw InputError("--grid", k, std::to_string(v), "finite values");
      spec.axes.push_back(std::move(axis));
    }
  }
  if (spec.axes.empty()) throw InputError("--grid", "grid", "", "at least one axis {key: values}");

  experiments::SweepResult result;
  {
    py::gil_scoped_release release;
    result = experiments::runSweep(spec, {});
  }
  const auto cols = experiments::resultColumns(spec.axes);
  py::dict out;
  const std::size_t n = result.runs.size();
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const std::string& name = cols[c];
    if (name == "status" || name == "stop_reason") {
      py::list l;
      for (const auto& run : result.runs) l.append(unquote(run.cells.at(c)));
      out[py::str(name)] = l;
    } else if (name == "on_station") {
      py::array_t<bool> a(static_cast<py::ssize_t>(n));
      for (std::size_t i = 0; i < n; ++i) a.mutable_data()[i] = result.runs[i].cells.at(c) == "true";
      out[py::str(name)] = a;
    } else {
      py::array_t<double> a(static_cast<py::ssize_t>(n));
      for (std::size_t i = 0; i < n; ++i) a.mutable_data()[i] = numberCell(result.runs[i].cells.at(c));
      out[py::str(name)] = a;
    }
  }
  return out;
}

}  // namespace

void defineSweep(py::module_& m) {
  m.def("_sweep", &sweep, py::arg("scenario"), py::arg("sets") = std::vector<std::string>{}, py::arg("grid"),
        py::arg("jobs") = 2,
        "Runs every combination of the grid (first axis slowest) over the scenario, in parallel, with the GIL "
        "released. grid: {key: values or 'start:stop:step'}. Returns the columns of the CLI sweep's results.csv "
        "as a dict: numpy arrays (NaN for an empty cell), status and stop_reason as lists of str.");
}

}  // namespace seahold::python

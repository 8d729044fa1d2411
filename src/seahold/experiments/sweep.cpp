#include "seahold/experiments/sweep.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "seahold/core/error.hpp"
#include "seahold/io/atomic_file.hpp"
#include "seahold/io/csv_writer.hpp"
#include "seahold/sim/run.hpp"

namespace seahold::experiments {

namespace {

double parseNumber(const std::string& text, const std::string& axis) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v)) throw InputError("--grid", axis, text, "a finite number");
  return v;
}

std::vector<std::string> splitOn(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream ss(s);
  for (std::string p; std::getline(ss, p, sep);) parts.push_back(p);
  return parts;
}

constexpr std::size_t kMaxValues = 100000;

std::vector<std::string> resultColumns(const std::vector<GridAxis>& axes) {
  std::vector<std::string> cols;
  for (const auto& a : axes) cols.push_back(a.key);
  for (const char* c : {"status", "on_station", "settling_time_s", "final_x_m", "final_y_m", "final_z_m",
                        "final_roll_deg", "final_pitch_deg", "final_yaw_deg", "max_excursion_m", "limit_cycle_m",
                        "drift_mps", "min_features", "sim_time_s", "stop_reason"})
    cols.push_back(c);
  return cols;
}

std::vector<std::string> resultCells(const std::vector<double>& values, const sim::Outcome& o) {
  std::vector<std::string> cells;
  for (double v : values) cells.push_back(io::formatNumber(v));
  cells.push_back(sim::toString(o.status));
  cells.push_back(o.on_station ? "true" : "false");
  cells.push_back(o.settling_time_s ? io::formatNumber(*o.settling_time_s) : "");
  for (const auto& v : {o.final_position_error_m, o.final_orientation_error_deg})  // empty: no steady state
    for (int k = 0; k < 3; ++k) cells.push_back(v ? io::formatNumber((*v)[k]) : "");
  for (double v : {o.max_excursion_m, o.limit_cycle_m, o.drift_mps}) cells.push_back(io::formatNumber(v));
  cells.push_back(std::to_string(o.min_features));
  cells.push_back(io::formatNumber(o.sim_time_s));
  cells.push_back("\"" + o.stop_reason + "\"");
  return cells;
}

/// Splits a results.csv line at the commas outside double quotes; cells keep their quotes.
std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) cells.emplace_back();
    else cells.back() += c;
  }
  return cells;
}

std::string valuesKey(const std::vector<std::string>& cells, std::size_t n) {
  std::string key;
  for (std::size_t i = 0; i < n; ++i) key += cells[i] + ",";
  return key;
}

/// The rows of an earlier results.csv of this sweep, in file order. Throws InputError when its
/// columns are not cols. Rows with the wrong number of cells are dropped (they are run again).
std::vector<std::vector<std::string>> readEarlierResults(const std::filesystem::path& file,
                                                        const std::vector<std::string>& cols) {
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  std::string expected;
  for (std::size_t i = 0; i < cols.size(); ++i) expected += (i ? "," : "") + cols[i];
  if (header != expected)
    throw InputError(file.string(), "--resume", header,
                     "the results.csv of the same grid, with the columns " + expected);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    auto cells = splitCsvLine(line);
    if (cells.size() == cols.size()) rows.push_back(std::move(cells));
  }
  return rows;
}

}  // namespace

GridAxis parseGridAxis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--grid", text, text, "key=start:stop:step or key=v1,v2,...");
  GridAxis axis{text.substr(0, eq), {}};
  const std::string spec = text.substr(eq + 1);
  if (spec.find(':') != std::string::npos) {
    const auto parts = splitOn(spec, ':');
    if (parts.size() != 3) throw InputError("--grid", axis.key, spec, "start:stop:step");
    const double a = parseNumber(parts[0], axis.key), b = parseNumber(parts[1], axis.key),
                 step = parseNumber(parts[2], axis.key);
    if (step == 0 || (b - a) * step < 0)
      throw InputError("--grid", axis.key, spec, "a non-zero step that goes from start towards stop");
    const double count = std::floor((b - a) / step + 1e-3) + 1;
    if (count > kMaxValues) throw InputError("--grid", axis.key, spec, "at most 100000 values per axis");
    for (int i = 0; i < static_cast<int>(count); ++i) axis.values.push_back(a + i * step);
  } else {
    for (const auto& p : splitOn(spec, ',')) axis.values.push_back(parseNumber(p, axis.key));
  }
  if (axis.values.empty()) throw InputError("--grid", axis.key, spec, "at least one value");
  return axis;
}

std::vector<std::vector<double>> gridPoints(const std::vector<GridAxis>& axes) {
  std::vector<std::vector<double>> points{{}};
  for (const auto& axis : axes) {
    std::vector<std::vector<double>> next;
    for (const auto& p : points)
      for (double v : axis.values) {
        auto q = p;
        q.push_back(v);
        next.push_back(std::move(q));
      }
    points = std::move(next);
  }
  return points;
}

SweepResult runSweep(const SweepSpec& spec, const std::filesystem::path& out_dir) {
  const auto points = gridPoints(spec.axes);
  std::vector<io::Scenario> scenarios;
  scenarios.reserve(points.size());
  for (const auto& p : points) {
    io::ScenarioRequest req = spec.base;
    for (std::size_t k = 0; k < p.size(); ++k) req.sets.push_back(spec.axes[k].key + "=" + io::formatNumber(p[k]));
    scenarios.push_back(io::loadScenario(req));
  }

  SweepResult result;
  result.runs.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) result.runs[i].values = points[i];
  const auto cols = resultColumns(spec.axes);
  const std::size_t status_col = spec.axes.size();

  // Resumption: the grid points already in results.csv are not run again; rows of other points
  // are kept after the grid's.
  std::vector<std::vector<std::string>> foreign_rows;
  if (spec.resume && !out_dir.empty() && std::filesystem::exists(out_dir / "results.csv")) {
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::vector<std::string> cells;
      for (double v : points[i]) cells.push_back(io::formatNumber(v));
      index[valuesKey(cells, cells.size())] = i;
    }
    for (auto& cells : readEarlierResults(out_dir / "results.csv", cols)) {
      const auto it = index.find(valuesKey(cells, spec.axes.size()));
      if (it == index.end()) {
        foreign_rows.push_back(std::move(cells));
        continue;
      }
      SweepRun& run = result.runs[it->second];
      run.finished = run.resumed = true;
      run.cells = std::move(cells);
      index.erase(it);
      ++result.resumed;
    }
  }

  const auto t0 = std::chrono::steady_clock::now();
  tbb::task_arena arena(spec.jobs);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, points.size(), [&](std::size_t i) {
      SweepRun& run = result.runs[i];
      if (run.resumed || (spec.stop && spec.stop->load())) return;
      sim::RunOptions opt;
      opt.stop = spec.stop;
      run.outcome = sim::runScenario(scenarios[i], opt);
      run.finished = run.outcome.status != sim::Status::Interrupted;
      if (run.finished) run.cells = resultCells(run.values, run.outcome);
    });
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::map<std::string, int> counts;
  int finished = 0;
  for (const auto& r : result.runs)
    if (r.finished) ++finished, ++counts[r.cells[status_col]];

  if (!out_dir.empty()) {
    // Every finished run, also when the sweep was interrupted: a re-run with --resume skips them.
    io::CsvWriter csv(out_dir / "results.csv", cols);
    for (const auto& r : result.runs)
      if (r.finished) csv.rowText(r.cells);
    for (const auto& cells : foreign_rows) csv.rowText(cells);
    csv.close();
    nlohmann::json j;
    j["runs"] = points.size();
    j["finished"] = finished;
    j["resumed"] = result.resumed;
    j["interrupted"] = spec.stop && spec.stop->load();
    j["wall_time_s"] = wall;
    j["jobs"] = spec.jobs;
    for (const auto& [status, n] : counts) j["status_counts"][status] = n;
    io::writeFileAtomically(out_dir / "summary.json", j.dump(2) + "\n");
  }
  result.wall_time_s = wall;
  result.brief = fmt::format("sweep: {} of {} runs finished in {:.2f} s with -j {}", finished, points.size(), wall,
                             spec.jobs);
  if (spec.resume) result.brief += fmt::format(" ({} resumed from results.csv)", result.resumed);
  for (const auto& [status, n] : counts) result.brief += fmt::format("\n  {:>10}: {}", status, n);
  return result;
}

}  // namespace seahold::experiments

#include "seahold/experiments/sweep.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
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
constexpr std::size_t kMaxPoints = 100000;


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
  cells.push_back(io::formatNumber(o.saturated_fraction));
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

std::string joinCells(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
  return line;
}

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The rows of an earlier results.csv or results.partial.csv of this sweep, in file order.
/// Throws InputError when its columns are not cols. A last line without its newline (cut by a
/// kill) and rows with the wrong number of cells are dropped: those runs are run again.
std::vector<std::vector<std::string>> readEarlierRows(const std::filesystem::path& file,
                                                      const std::vector<std::string>& cols,
                                                      const std::atomic<bool>* stop) {
  const std::string text = readText(file);
  std::vector<std::vector<std::string>> rows;
  std::size_t at = 0;
  bool header = true;
  const std::string expected = joinCells(cols);
  while (at < text.size()) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) break;  // an unfinished last line
    const std::string line = text.substr(at, nl - at);
    at = nl + 1;
    if (header) {
      if (line != expected)
        throw InputError(file.string(), "--resume", line, "the rows of the same grid, with the columns " + expected);
      header = false;
      continue;
    }
    if (stop && stop->load() && rows.size() % 1024 == 0) break;
    auto cells = splitCsvLine(line);
    if (cells.size() == cols.size()) rows.push_back(std::move(cells));
  }
  return rows;
}

/// What identifies a sweep: the resolved base scenario (with its --set values), the --set values
/// and the grid. Kept in sweep.json; --resume refuses a folder whose identity differs.
nlohmann::json sweepIdentity(const io::Scenario& base, const SweepSpec& spec) {
  nlohmann::json id;
  id["base_scenario"] = base.resolved_yaml;
  id["sets"] = spec.base.sets;
  id["grid"] = nlohmann::json::array();
  for (const auto& a : spec.axes) {
    std::vector<std::string> values;
    for (double v : a.values) values.push_back(io::formatNumber(v));
    id["grid"].push_back({{"key", a.key}, {"values", values}});
  }
  return id;
}

/// Throws InputError naming what differs between the folder's sweep.json and this sweep.
void checkSameSweep(const std::filesystem::path& file, const nlohmann::json& folder, const nlohmann::json& mine) {
  auto differs = [&](const char* key, const std::string& what, const std::string& hint) {
    if (!folder.contains(key) || folder[key] != mine[key])
      throw InputError(file.string(), "--resume", what,
                       "the same " + what + " as the sweep in this folder (" + hint +
                           "); resume with the original command, or use another --out");
  };
  differs("sets", "--set values", "it was run with --set " + folder.value("sets", nlohmann::json::array()).dump());
  differs("grid", "grid", "it was run with the grid " + folder.value("grid", nlohmann::json::array()).dump());
  differs("base_scenario", "base scenario", "the resolved scenario differs");
}

}  // namespace

std::vector<std::string> resultColumns(const std::vector<GridAxis>& axes) {
  std::vector<std::string> cols;
  for (const auto& a : axes) cols.push_back(a.key);
  for (const char* c : {"status", "on_station", "settling_time_s", "final_x_m", "final_y_m", "final_z_m",
                        "final_roll_deg", "final_pitch_deg", "final_yaw_deg", "max_excursion_m", "limit_cycle_m",
                        "drift_mps", "min_features", "saturated_fraction", "sim_time_s", "stop_reason"})
    cols.push_back(c);
  return cols;
}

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
  double total = 1;
  std::string sizes;
  for (const auto& axis : axes) {
    total *= static_cast<double>(axis.values.size());
    sizes += (sizes.empty() ? "" : " x ") + std::to_string(axis.values.size());
  }
  if (total > static_cast<double>(kMaxPoints))
    throw InputError("--grid", "", sizes + " = " + fmt::format("{:.0f}", total) + " runs",
                     "at most " + std::to_string(kMaxPoints) + " runs in all (the product of the axes' sizes)");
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

namespace {

io::ScenarioRequest pointRequest(const SweepSpec& spec, const std::vector<double>& p) {
  io::ScenarioRequest req = spec.base;
  for (std::size_t k = 0; k < p.size(); ++k) req.sets.push_back(spec.axes[k].key + "=" + io::formatNumber(p[k]));
  return req;
}

bool stopped(const SweepSpec& spec) { return spec.stop && spec.stop->load(); }

SweepResult interruptedResult(SweepResult result, std::size_t points, const std::filesystem::path& out_dir,
                              const char* stage) {
  int finished = 0;
  for (const auto& r : result.runs) finished += r.finished;
  result.interrupted = true;
  result.brief = fmt::format("sweep interrupted while {}: {} of {} runs finished", stage, finished, points);
  if (!out_dir.empty() && finished > 0)
    result.brief += fmt::format(" (their rows are in {}; add --resume to finish the sweep)",
                                (out_dir / "results.partial.csv").string());
  return result;
}

}  // namespace

SweepResult runSweep(const SweepSpec& spec, const std::filesystem::path& out_dir) {
  namespace fs = std::filesystem;
  const auto points = gridPoints(spec.axes);
  SweepResult result;
  result.runs.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) result.runs[i].values = points[i];

  // Every variant is validated before any runs (and reloaded by its run: a 10^5-point grid of
  // resolved scenarios is not kept in memory). SIGINT is checked between loads.
  const io::Scenario base = io::loadScenario(spec.base);
  for (const auto& p : points) {
    if (stopped(spec)) return interruptedResult(std::move(result), points.size(), {}, "loading the scenarios");
    (void)io::loadScenario(pointRequest(spec, p));
  }

  const auto cols = resultColumns(spec.axes);
  const std::size_t status_col = spec.axes.size();
  const nlohmann::json identity = sweepIdentity(base, spec);

  // Resumption: the rows of results.partial.csv (and of results.csv once the sweep was complete)
  // of the same sweep (sweep.json) are not run again.
  std::vector<std::vector<std::string>> earlier;
  if (!out_dir.empty() && spec.resume) {
    const fs::path id_file = out_dir / "sweep.json";
    if (fs::exists(id_file)) {
      nlohmann::json folder;
      try {
        folder = nlohmann::json::parse(readText(id_file));
      } catch (const nlohmann::json::exception& e) {
        throw InputError(id_file.string(), "--resume", "", std::string("a readable sweep.json (") + e.what() + ")");
      }
      checkSameSweep(id_file, folder, identity);
      if (folder.value("complete", false) && fs::exists(out_dir / "results.csv"))
        earlier = readEarlierRows(out_dir / "results.csv", cols, spec.stop);
      if (fs::exists(out_dir / "results.partial.csv"))
        for (auto& row : readEarlierRows(out_dir / "results.partial.csv", cols, spec.stop))
          earlier.push_back(std::move(row));
    } else if (fs::exists(out_dir / "results.csv") || fs::exists(out_dir / "results.partial.csv")) {
      throw InputError(id_file.string(), "--resume", "",
                       "the sweep.json that says which sweep the folder's results belong to (the folder holds "
                       "results without it, so they cannot be resumed safely)");
    }
    if (stopped(spec)) return interruptedResult(std::move(result), points.size(), {}, "reading earlier results");
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::vector<std::string> cells;
      for (double v : points[i]) cells.push_back(io::formatNumber(v));
      index[valuesKey(cells, cells.size())] = i;
    }
    for (auto& cells : earlier) {
      const auto it = index.find(valuesKey(cells, spec.axes.size()));
      if (it == index.end()) continue;  // a repeated row
      SweepRun& run = result.runs[it->second];
      run.finished = run.resumed = true;
      run.cells = std::move(cells);
      index.erase(it);
      ++result.resumed;
    }
  }

  // The folder now belongs to this sweep: sweep.json (not complete) and results.partial.csv with
  // the header and the rows already known; every run that finishes appends its row at once.
  std::unique_ptr<io::AppendFile> log;
  if (!out_dir.empty()) {
    nlohmann::json id = identity;
    id["complete"] = false;
    id["columns"] = cols;
    io::writeFileAtomically(out_dir / "sweep.json", id.dump(2) + "\n");
    io::AtomicFile partial(out_dir / "results.partial.csv");
    partial.write(joinCells(cols) + "\n");
    for (const auto& r : result.runs)
      if (r.resumed) partial.write(joinCells(r.cells) + "\n");
    partial.commit();
    log = std::make_unique<io::AppendFile>(out_dir / "results.partial.csv");
  }

  std::mutex log_mutex;
  const auto t0 = std::chrono::steady_clock::now();
  tbb::task_arena arena(spec.jobs);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, points.size(), [&](std::size_t i) {
      SweepRun& run = result.runs[i];
      if (run.resumed || stopped(spec)) return;
      sim::RunOptions opt;
      opt.stop = spec.stop;
      run.outcome = sim::runScenario(io::loadScenario(pointRequest(spec, run.values)), opt);
      run.finished = run.outcome.status != sim::Status::Interrupted;
      if (!run.finished) return;
      run.cells = resultCells(run.values, run.outcome);
      if (log) {
        const std::lock_guard<std::mutex> hold(log_mutex);
        log->append(joinCells(run.cells) + "\n");
      }
    });
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.wall_time_s = wall;

  std::map<std::string, int> counts;
  int finished = 0;
  for (const auto& r : result.runs)
    if (r.finished) ++finished, ++counts[r.cells[status_col]];
  if (stopped(spec) || finished < static_cast<int>(points.size()))
    return interruptedResult(std::move(result), points.size(), out_dir, "running");

  if (!out_dir.empty()) {
    // Complete: results.csv in grid order (an earlier complete one is replaced only now).
    io::CsvWriter csv(out_dir / "results.csv", cols);
    std::size_t written = 0;
    for (const auto& r : result.runs) {
      if (++written % 1024 == 0 && stopped(spec)) {
        csv.discard();
        return interruptedResult(std::move(result), points.size(), out_dir, "writing results.csv");
      }
      csv.rowText(r.cells);
    }
    csv.close();
    nlohmann::json j;
    j["runs"] = points.size();
    j["finished"] = finished;
    j["resumed"] = result.resumed;
    j["wall_time_s"] = wall;
    j["jobs"] = spec.jobs;
    for (const auto& [status, n] : counts) j["status_counts"][status] = n;
    io::writeFileAtomically(out_dir / "summary.json", j.dump(2) + "\n");
    nlohmann::json id = identity;
    id["complete"] = true;
    id["columns"] = cols;
    io::writeFileAtomically(out_dir / "sweep.json", id.dump(2) + "\n");
    log.reset();
    fs::remove(out_dir / "results.partial.csv");
  }
  result.brief = fmt::format("sweep: {} of {} runs finished in {:.2f} s with -j {}", finished, points.size(), wall,
                             spec.jobs);
  if (spec.resume) result.brief += fmt::format(" ({} resumed)", result.resumed);
  for (const auto& [status, n] : counts) result.brief += fmt::format("\n  {:>10}: {}", status, n);
  return result;
}

}  // namespace seahold::experiments

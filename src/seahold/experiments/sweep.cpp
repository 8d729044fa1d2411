#include "seahold/experiments/sweep.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "seahold/core/error.hpp"
#include "seahold/experiments/sweep_files.hpp"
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
void checkSameSweep(const std::filesystem::path& file, const nlohmann::json& folder, const nlohmann::json& mine,
                    const nlohmann::json& shard) {
  const std::string what = sweep_files::identityDifference(folder, mine);
  if (!what.empty())
    throw InputError(file.string(), "--resume", what,
                     "the same " + what.substr(0, what.find(" (")) +
                         " as the sweep in this folder; resume with the original command, or use another --out");
  if (folder.value("shard", nlohmann::json()) != shard)
    throw InputError(file.string(), "--resume", "--shard " + shard.dump(),
                     "the same --shard as the sweep in this folder (" + folder.value("shard", nlohmann::json()).dump() +
                         ")");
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
  std::set<std::string> seen;
  for (double v : axis.values)
    if (!seen.insert(io::formatNumber(v)).second)
      throw InputError("--grid", axis.key, io::formatNumber(v), "each value once (a value listed twice)");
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

using namespace sweep_files;

io::ScenarioRequest pointRequest(const SweepSpec& spec, const std::vector<double>& p) {
  io::ScenarioRequest req = spec.base;
  for (std::size_t k = 0; k < p.size(); ++k) req.sets.push_back(spec.axes[k].key + "=" + io::formatNumber(p[k]));
  return req;
}

bool stopped(const SweepSpec& spec) { return spec.stop && spec.stop->load(); }

/// Runs one variant; nothing when it was interrupted.
std::optional<PointRow> runPoint(const SweepSpec& spec, const std::vector<double>& values, sim::Outcome* outcome) {
  const auto t0 = std::chrono::steady_clock::now();
  sim::RunOptions opt;
  opt.stop = spec.stop;
  sim::Outcome o = sim::runScenario(io::loadScenario(pointRequest(spec, values)), opt);
  if (o.status == sim::Status::Interrupted) return std::nullopt;
  PointRow row{joinCells(resultCells(values, o)),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
  if (outcome) *outcome = std::move(o);
  return row;
}

/// The default executor: oneTBB with `jobs` threads over the pending points.
class ThreadExecutor final : public SweepExecutor {
 public:
  explicit ThreadExecutor(int jobs) : jobs_(jobs) {}
  void execute(const std::vector<std::size_t>& pending, const RunPoint& run, const RowDone& done) override {
    tbb::task_arena arena(jobs_);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, pending.size(), [&](std::size_t k) {
        if (auto row = run(pending[k])) done(pending[k], *row);
      });
    });
  }

 private:
  int jobs_;
};

SweepResult interruptedResult(SweepResult result, const std::filesystem::path& out_dir, const char* stage) {
  int finished = 0, in_shard = 0;
  for (const auto& r : result.runs) finished += r.finished, in_shard += r.in_shard;
  result.interrupted = true;
  result.brief = fmt::format("sweep interrupted while {}: {} of {} runs finished", stage, finished, in_shard);
  if (!out_dir.empty() && finished > 0)
    result.brief += fmt::format(" (their rows are in {}; add --resume to finish the sweep)",
                                (out_dir / "results.partial.csv").string());
  return result;
}

void checkShard(const SweepSpec& spec) {
  if (spec.shard_count < 1 || spec.shard_count > static_cast<int>(kMaxPoints) || spec.shard_index < 0 ||
      spec.shard_index >= spec.shard_count)
    throw InputError("command line", "--shard", fmt::format("{}/{}", spec.shard_index, spec.shard_count),
                     "k/N with 1 <= N <= 100000 and 0 <= k < N");
}

}  // namespace

SweepExecutor::RunPoint gridPointRunner(const SweepSpec& spec) {
  auto points = std::make_shared<const std::vector<std::vector<double>>>(gridPoints(spec.axes));
  return [spec, points](std::size_t i) -> std::optional<PointRow> {
    if (i >= points->size()) throw std::out_of_range("grid point " + std::to_string(i) + " is not in the grid");
    return runPoint(spec, (*points)[i], nullptr);
  };
}

SweepResult runSweep(const SweepSpec& spec, const std::filesystem::path& out_dir) {
  namespace fs = std::filesystem;
  checkShard(spec);
  const auto points = gridPoints(spec.axes);
  SweepResult result;
  result.runs.resize(points.size());
  std::size_t in_shard = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    result.runs[i].values = points[i];
    result.runs[i].in_shard = static_cast<int>(i % spec.shard_count) == spec.shard_index;
    in_shard += result.runs[i].in_shard;
  }

  // Every variant is validated before any runs (and reloaded by its run: a 10^5-point grid of
  // resolved scenarios is not kept in memory). SIGINT is checked between loads.
  const io::Scenario base = io::loadScenario(spec.base);
  for (const auto& p : points) {
    if (stopped(spec)) return interruptedResult(std::move(result), {}, "loading the scenarios");
    (void)io::loadScenario(pointRequest(spec, p));
  }

  const auto cols = resultColumns(spec.axes);
  const std::size_t status_col = spec.axes.size();
  const nlohmann::json identity = sweepIdentity(base, spec);
  const nlohmann::json shard =
      spec.shard_count > 1 ? nlohmann::json{{"index", spec.shard_index}, {"count", spec.shard_count}} : nlohmann::json();

  // Resumption: the rows of results.partial.csv (and of results.csv once the sweep was complete)
  // of the same sweep (sweep.json) are not run again.
  std::vector<std::vector<std::string>> earlier;
  if (!out_dir.empty() && spec.resume) {
    const fs::path id_file = out_dir / "sweep.json";
    if (fs::exists(id_file)) {
      const nlohmann::json folder = readSweepJson(id_file, "--resume");
      checkSameSweep(id_file, folder, identity, shard);
      if (folder.value("complete", false) && fs::exists(out_dir / "results.csv"))
        earlier = readRows(out_dir / "results.csv", cols, spec.stop);
      if (fs::exists(out_dir / "results.partial.csv"))
        for (auto& row : readRows(out_dir / "results.partial.csv", cols, spec.stop)) earlier.push_back(std::move(row));
    } else if (fs::exists(out_dir / "results.csv") || fs::exists(out_dir / "results.partial.csv")) {
      throw InputError(id_file.string(), "--resume", "",
                       "the sweep.json that says which sweep the folder's results belong to (the folder holds "
                       "results without it, so they cannot be resumed safely)");
    }
    if (stopped(spec)) return interruptedResult(std::move(result), {}, "reading earlier results");
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!result.runs[i].in_shard) continue;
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
  nlohmann::json folder_json = identity;
  folder_json["fingerprint"] = fingerprint(identity);
  folder_json["shard"] = shard;
  folder_json["columns"] = cols;
  std::unique_ptr<io::AppendFile> log;
  if (!out_dir.empty()) {
    folder_json["complete"] = false;
    io::writeFileAtomically(out_dir / "sweep.json", folder_json.dump(2) + "\n");
    io::AtomicFile partial(out_dir / "results.partial.csv");
    partial.write(joinCells(cols) + "\n");
    for (const auto& r : result.runs)
      if (r.resumed) partial.write(joinCells(r.cells) + "\n");
    partial.commit();
    log = std::make_unique<io::AppendFile>(out_dir / "results.partial.csv", /*durable=*/true);
  }

  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (result.runs[i].in_shard && !result.runs[i].resumed) pending.push_back(i);
  std::vector<double> run_wall(points.size(), -1.0);
  std::mutex log_mutex;
  const SweepExecutor::RunPoint run = [&](std::size_t i) -> std::optional<PointRow> {
    if (stopped(spec)) return std::nullopt;
    return runPoint(spec, result.runs[i].values, &result.runs[i].outcome);
  };
  const SweepExecutor::RowDone done = [&](std::size_t i, const PointRow& row) {
    const std::lock_guard<std::mutex> hold(log_mutex);
    SweepRun& r = result.runs.at(i);
    if (r.finished || !r.in_shard) return;  // a row that came twice, or for another shard
    auto cells = splitCsvLine(row.row);
    if (cells.size() != cols.size()) throw std::runtime_error("a row of " + std::to_string(cells.size()) + " cells");
    const auto t = std::chrono::steady_clock::now();
    if (log) log->append(row.row + "\n");
    result.row_write_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    r.cells = std::move(cells);
    r.finished = true;
    run_wall[i] = row.wall_s;
  };
  const auto t0 = std::chrono::steady_clock::now();
  ThreadExecutor threads(spec.jobs);
  (spec.executor ? *spec.executor : static_cast<SweepExecutor&>(threads)).execute(pending, run, done);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.wall_time_s = wall;

  std::map<std::string, int> counts;
  std::size_t finished = 0;
  for (const auto& r : result.runs)
    if (r.finished) ++finished, ++counts[r.cells[status_col]];
  if (stopped(spec) || finished < in_shard)
    return interruptedResult(std::move(result), out_dir, "running");

  if (!out_dir.empty()) {
    // Complete: results.csv in grid order (an earlier complete one is replaced only now), then
    // summary.json, then sweep.json says complete; a kill in between leaves every row in
    // results.partial.csv for --resume.
    io::CsvWriter csv(out_dir / "results.csv", cols);
    std::size_t written = 0;
    for (const auto& r : result.runs) {
      if (!r.in_shard) continue;
      if (++written % 1024 == 0 && stopped(spec)) {
        csv.discard();
        return interruptedResult(std::move(result), out_dir, "writing results.csv");
      }
      csv.rowText(r.cells);
    }
    csv.close();
    nlohmann::json j;
    j["runs"] = in_shard;
    j["finished"] = finished;
    j["resumed"] = result.resumed;
    j["wall_time_s"] = wall;
    j["jobs"] = spec.jobs;
    j["row_write_s"] = result.row_write_s;
    for (const auto& [status, n] : counts) j["status_counts"][status] = n;
    j["run_wall_time_s"] = nlohmann::json::array();  // grid order, this shard's runs; null: resumed
    for (std::size_t i = 0; i < points.size(); ++i)
      if (result.runs[i].in_shard)
        j["run_wall_time_s"].push_back(run_wall[i] >= 0 ? nlohmann::json(run_wall[i]) : nlohmann::json());
    io::writeFileAtomically(out_dir / "summary.json", j.dump(2) + "\n");
    folder_json["complete"] = true;
    io::writeFileAtomically(out_dir / "sweep.json", folder_json.dump(2) + "\n");
    log.reset();
    fs::remove(out_dir / "results.partial.csv");
  }
  result.brief = fmt::format("sweep: {} of {} runs finished in {:.2f} s with -j {}", finished, in_shard, wall,
                             spec.jobs);
  if (spec.shard_count > 1) result.brief += fmt::format(" (shard {}/{})", spec.shard_index, spec.shard_count);
  if (spec.resume) result.brief += fmt::format(" ({} resumed)", result.resumed);
  for (const auto& [status, n] : counts) result.brief += fmt::format("\n  {:>10}: {}", status, n);
  return result;
}

}  // namespace seahold::experiments

// One control period of the chapter 6 loop and its parts, the same for the BlueROV2 Heavy (8
// thrusters, the 6-d.o.f. law and the wrench allocation) beside ANGUS 003, and the 176-run sweep.
//   build/release/bin/bench_control_period [--benchmark_filter=...]
// Targets (issue "foundation"): one period under 20 us; the 176 x 600 s sweep under 10 s with -j 2.
#include <benchmark/benchmark.h>

#include "seahold/experiments/sweep.hpp"
#include "seahold/geometry/planar_motion_estimator.hpp"
#include "seahold/io/data_paths.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/servo/control_law.hpp"
#include "seahold/sim/controller.hpp"
#include "seahold/sim/point_sensor.hpp"
#include "seahold/sim/run.hpp"
#include "seahold/vehicle/propagator.hpp"
#include "seahold/vehicle/thruster_allocator.hpp"

namespace {

using namespace seahold;

const io::Scenario& run1() {
  static const io::Scenario sc = io::loadScenario({.preset = "ch6-run1"});
  return sc;
}

/// A camera pose a few centimetres off station, as during the transient.
Pose offStation() {
  Vec6 eta;
  eta << -0.05, 0.03, 0.01, -0.007, 0.011, 0.002;
  return poseFromEta(eta);
}

void BM_Sense(benchmark::State& state) {
  sim::PointSensor sensor(run1().camera, run1().target_points, {});
  Rng rng(1);
  const Pose wMc = offStation();
  for (auto _ : state) benchmark::DoNotOptimize(sensor.observe(wMc, rng).num_visible);
}
BENCHMARK(BM_Sense);

void BM_Estimate(benchmark::State& state) {
  sim::PointSensor sensor(run1().camera, run1().target_points, {});
  Rng rng(1);
  const std::vector<Vec2> m_d = sensor.observe(Pose::identity(), rng).m;
  const std::vector<Vec2> m_c = sensor.observe(offStation(), rng).m;
  geometry::PlanarMotionEstimator estimator({});
  for (auto _ : state) benchmark::DoNotOptimize(estimator.estimate(m_d, m_c, m_d[0], m_c[0], rng));
}
BENCHMARK(BM_Estimate);

void BM_Control(benchmark::State& state) {
  sim::PointSensor sensor(run1().camera, run1().target_points, {});
  Rng rng(1);
  const std::vector<Vec2> m_d = sensor.observe(Pose::identity(), rng).m;
  const std::vector<Vec2> m_c = sensor.observe(offStation(), rng).m;
  geometry::PlanarMotionEstimator estimator({});
  const auto est = estimator.estimate(m_d, m_c, m_d[0], m_c[0], rng);
  servo::ReducedTwoHalfDController law;
  for (auto _ : state) {
    const auto task = servo::twoHalfDTask(sim::twoHalfDMeasurement(*est));
    benchmark::DoNotOptimize(law.update(*task));
  }
}
BENCHMARK(BM_Control);

void BM_Integrate200ms(benchmark::State& state) {
  const auto model = io::loadVehicleFile(run1().vehicle_file);
  vehicle::VehicleState s;
  const Vec4 U(0.3, 0.25, -0.1, 0.2);
  for (auto _ : state) {
    s = {};
    benchmark::DoNotOptimize(vehicle::propagate(*model, s, run1().current_W, U, 0.2, 0.01));
  }
}
BENCHMARK(BM_Integrate200ms);

/// The same period for the BlueROV2 Heavy (`fossen` kind, 8 thrusters through their thrust
/// curves): compare with BM_Integrate200ms of the same run.
void BM_Integrate200msBlueRov2Heavy(benchmark::State& state) {
  const auto model = io::loadVehicleFile(io::resolveDataFile("vehicles", "bluerov2-heavy", "vehicle", ""));
  vehicle::VehicleState s;
  Eigen::VectorXd U(8);
  U << 0.3, 0.25, -0.3, -0.25, 0.1, 0.1, 0.1, 0.1;
  for (auto _ : state) {
    s = {};
    benchmark::DoNotOptimize(vehicle::propagate(*model, s, run1().current_W, U, 0.2, 0.01));
  }
}
BENCHMARK(BM_Integrate200msBlueRov2Heavy);

/// The demand-to-commands step of each vehicle: ANGUS's A1 mapping of [u v w r] and the
/// BlueROV2's allocation of a body wrench (pseudo-inverse, inside the thrust ranges, then the
/// inverse thrust curves), at a demand that saturates neither.
void BM_AllocateAngusA1(benchmark::State& state) {
  const auto model = io::loadVehicleFile(run1().vehicle_file);
  const auto allocator = vehicle::makeAllocator(*model, {.saturate = true});
  const Vec4 demand(0.3, 0.2, -0.1, 0.05);
  for (auto _ : state) benchmark::DoNotOptimize(allocator->command(demand).U);
}
BENCHMARK(BM_AllocateAngusA1);

void BM_AllocateBlueRov2Heavy(benchmark::State& state) {
  const io::Scenario sc = io::loadScenario({.preset = "bluerov2-points"});
  const auto model = io::loadScenarioVehicle(sc);
  const auto allocator = vehicle::makeAllocator(*model, {.saturate = true});
  Vec6 tau;
  tau << 12.0, -8.0, 5.0, 0.3, -0.2, 0.4;
  for (auto _ : state) benchmark::DoNotOptimize(allocator->commandWrench(tau).U);
}
BENCHMARK(BM_AllocateBlueRov2Heavy);

/// The whole loop without a run folder, reported per period: `preset`'s run.
void controlPeriodInLoop(benchmark::State& state, const char* preset) {
  const io::Scenario sc = io::loadScenario({.preset = preset});
  const double periods = sc.duration / sc.control.Ts + 1;
  for (auto _ : state) benchmark::DoNotOptimize(sim::runScenario(sc).steps);
  // kIsRate divides by the time, kInvert turns it into time per unit: 1e-6 periods -> us/period.
  state.counters["us_per_period"] =
      benchmark::Counter(1e-6 * periods, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
/// ANGUS 003: a 600 s run of ch6-run1 (4 thrusters, the reduced 2 1/2 D law, A1).
void BM_ControlPeriodInLoop(benchmark::State& state) { controlPeriodInLoop(state, "ch6-run1"); }
BENCHMARK(BM_ControlPeriodInLoop)->Unit(benchmark::kMillisecond);
/// The BlueROV2 Heavy: a 300 s run of bluerov2-points (8 thrusters, the 2.5d-6dof law, the
/// wrench allocation and the inverse thrust curves), on ideal points as ch6-run1.
void BM_ControlPeriodInLoopBlueRov2Heavy(benchmark::State& state) { controlPeriodInLoop(state, "bluerov2-points"); }
BENCHMARK(BM_ControlPeriodInLoopBlueRov2Heavy)->Unit(benchmark::kMillisecond);
/// The same with the 50 Hz attitude hold: 10 inner steps per period, each allocated again.
void BM_ControlPeriodInLoopBlueRov2HeavyAttitudeHold(benchmark::State& state) {
  controlPeriodInLoop(state, "bluerov2-points-attitude-hold");
}
BENCHMARK(BM_ControlPeriodInLoopBlueRov2HeavyAttitudeHold)->Unit(benchmark::kMillisecond);

/// R6.3 a: 176 runs of 600 s with -j 2 (wall time).
void BM_Sweep176(benchmark::State& state) {
  experiments::SweepSpec spec;
  spec.base.preset = "ch6-run1";
  spec.axes = {experiments::parseGridAxis("current.0=0:-1.0:-0.1"), experiments::parseGridAxis("current.1=0:-0.3:-0.1"),
               experiments::parseGridAxis("current.2=0:-0.3:-0.1")};
  spec.jobs = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(experiments::runSweep(spec, {}).runs.size());
}
BENCHMARK(BM_Sweep176)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

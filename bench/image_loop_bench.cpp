// One control period of the closed loop on rendered images (angus-2.5d-images, ch7-vs-1) and its
// parts: render, track, estimate, control, integrate.
//   build/release/bin/bench_image_loop
// Target (issue "vision in the loop"): at least 300 periods per second on one core.
#include <benchmark/benchmark.h>

#include "seahold/io/scenario.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/sim/image_sensor.hpp"
#include "seahold/geometry/planar_motion_estimator.hpp"
#include "seahold/sim/run.hpp"
#include "seahold/vehicle/propagator.hpp"

namespace {

using namespace seahold;

sim::ImageSensorOptions defaultSensor() {
  sim::ImageSensorOptions o;
  o.render.seabed.distance_m = 3.0;
  o.render.lamp.level_percent = 60.0;
  o.render.sensor.gain_dn *= 10.0;
  o.tracker.levels = 3;
  return o;
}

Pose pose(double x) { return {Mat3::Identity(), Vec3(x, 0.5 * x, 0.0)}; }

void BM_RenderFrame(benchmark::State& state) {
  const auto o = defaultSensor();
  const scene::Renderer renderer(o.render);
  cv::Mat frame;
  Rng rng(1);
  for (auto _ : state) renderer.render(pose(0.01), frame, &rng);
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond);

/// Render + track one frame (the sensor of a period), moving 4 mm a frame.
void BM_SensePeriod(benchmark::State& state) {
  sim::ImageSensor sensor(defaultSensor());
  Rng rng(1);
  double x = 0.0;
  sensor.observe(pose(x), 0.0, rng);
  for (auto _ : state) {
    x += 0.004;
    if (x > 0.2) x = 0.0;  // back and forth over the start keeps the features in view
    benchmark::DoNotOptimize(sensor.observe(pose(x), 0.0, rng).num_visible);
  }
}
BENCHMARK(BM_SensePeriod)->Unit(benchmark::kMillisecond);

void BM_EstimateRansac20(benchmark::State& state) {
  sim::ImageSensor sensor(defaultSensor());
  Rng rng(1);
  sensor.observe(pose(0.0), 0.0, rng);
  const auto& obs = sensor.observe(pose(0.01), 0.0, rng);
  std::vector<Vec2> md, mc;
  for (std::size_t i = 0; i < obs.size(); ++i)
    if (obs.visible[i]) md.push_back(obs.m_star[i]), mc.push_back(obs.m[i]);
  geometry::PlanarMotionEstimator est({.robust = true});
  for (auto _ : state) benchmark::DoNotOptimize(est.estimate(md, mc, md[0], std::nullopt, rng));
}
BENCHMARK(BM_EstimateRansac20);

/// Whole runs without a run folder, reported per period.
void BM_PeriodInLoop(benchmark::State& state, const char* preset) {
  const io::Scenario sc = io::loadScenario({.preset = preset, .sets = {"duration=60"}});
  const double periods = sc.duration / sc.control.Ts + 1;
  for (auto _ : state) benchmark::DoNotOptimize(sim::runScenario(sc).steps);
  state.counters["periods_per_s"] = benchmark::Counter(periods, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_PeriodInLoop, angus_2_5d_images, "angus-2.5d-images")->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_PeriodInLoop, ch7_vs_1, "ch7-vs-1")->Unit(benchmark::kSecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();

// The cost of relocalisation (tracking/relocaliser.hpp), side by side with one tracked frame
// of the chapter 5 tracker on the same image size.
//
// Images: OpenCV's graf1 -> graf3 (800 x 640, a 40 deg change of viewpoint) from
// scripts/fetch_test_data.sh ($SEAHOLD_TESTDATA_DIR, default build/testdata), and their
// 512 x 512 centre crops (the loop's camera, table 5.1).
//   relocalise/<method>/<size>  : Relocaliser::locate (detect + describe the current image,
//                                 ratio-tested matching, RANSAC, gate); the reference is
//                                 described once, outside the loop
//   reference/<method>/<size>   : Relocaliser::setReference (done once per run)
//   tracker_frame/<size>        : Tracker::track of 20 features, 21 px windows, 1 level, on the
//                                 reference image shifted by 0.5 px back and forth
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "seahold/tracking/relocaliser.hpp"
#include "seahold/tracking/tracker.hpp"

namespace {

namespace tracking = seahold::tracking;

struct Pair {
  cv::Mat ref, cur;
};

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("SEAHOLD_TESTDATA_DIR"); env != nullptr && *env != '\0') return env;
  return "build/testdata";
}

/// size 0: the full images; else the centre crops of size x size.
const Pair* graf(int size) {
  static const Pair full{cv::imread((dataDir() / "graf1.png").string(), cv::IMREAD_GRAYSCALE),
                         cv::imread((dataDir() / "graf3.png").string(), cv::IMREAD_GRAYSCALE)};
  static const Pair crop = [] {
    if (full.ref.empty() || full.cur.empty()) return Pair{};
    const cv::Rect r((full.ref.cols - 512) / 2, (full.ref.rows - 512) / 2, 512, 512);
    return Pair{full.ref(r).clone(), full.cur(r).clone()};
  }();
  const Pair& p = size == 0 ? full : crop;
  return p.ref.empty() || p.cur.empty() ? nullptr : &p;
}

tracking::DescriptorMethod method(int m) { return m == 0 ? tracking::DescriptorMethod::Sift : tracking::DescriptorMethod::Orb; }

void BM_Relocalise(benchmark::State& state) {
  const Pair* p = graf(static_cast<int>(state.range(1)));
  if (!p) {
    state.SkipWithError("no graf1/graf3: run scripts/fetch_test_data.sh");
    return;
  }
  tracking::Relocaliser r({.method = method(static_cast<int>(state.range(0)))});
  r.setReference(p->ref);
  int ok = 0, inliers = 0;
  for (auto _ : state) {
    const auto loc = r.locate(p->cur);
    benchmark::DoNotOptimize(loc);
    if (loc) ++ok, inliers = loc->inliers;
  }
  state.counters["located"] = benchmark::Counter(ok, benchmark::Counter::kAvgIterations);
  state.counters["inliers"] = inliers;
}

void BM_Reference(benchmark::State& state) {
  const Pair* p = graf(static_cast<int>(state.range(1)));
  if (!p) {
    state.SkipWithError("no graf1/graf3: run scripts/fetch_test_data.sh");
    return;
  }
  tracking::Relocaliser r({.method = method(static_cast<int>(state.range(0)))});
  for (auto _ : state) r.setReference(p->ref);
}

void BM_TrackerFrame(benchmark::State& state) {
  const Pair* p = graf(static_cast<int>(state.range(0)));
  if (!p) {
    state.SkipWithError("no graf1/graf3: run scripts/fetch_test_data.sh");
    return;
  }
  cv::Mat shifted;
  const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, 0.5, 0, 1, 0.5);
  cv::warpAffine(p->ref, shifted, M, p->ref.size());
  tracking::Tracker t({.max_features = 20, .window = 21, .levels = 1});
  t.start(p->ref);
  bool flip = false;
  for (auto _ : state) {
    t.track(flip ? p->ref : shifted);
    flip = !flip;
  }
  state.counters["tracked"] = t.summary().n_tracked;
}

void relocaliseArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"method(0=sift,1=orb)", "size(0=800x640)"});
  for (int m : {0, 1})
    for (int s : {0, 512}) b->Args({m, s});
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_Relocalise)->Apply(relocaliseArgs);
BENCHMARK(BM_Reference)->Apply(relocaliseArgs);
BENCHMARK(BM_TrackerFrame)->ArgName("size(0=800x640)")->Arg(0)->Arg(512)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

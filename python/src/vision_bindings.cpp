// Vision usable on its own: seahold.homography (normalised DLT, 4.3.2), seahold.tsai (Tsai's
// decomposition, 4.3.3), seahold.track (the Shi-Tomasi-Kanade tracker on numpy frames) and
// seahold.render (the seabed renderer of `seahold render`).
#include <opencv2/core.hpp>

#include "bindings.hpp"
#include "seahold/core/error.hpp"
#include "seahold/geometry/homography.hpp"
#include "seahold/geometry/tsai_decomposition.hpp"
#include "seahold/scene/render_scenario.hpp"
#include "seahold/scene/renderer.hpp"
#include "seahold/tracking/tracker.hpp"

namespace seahold::python {

namespace {

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<Vec2> points(const Points& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw InputError("", name, "shape " + py::str(a.attr("shape")).cast<std::string>(), "an (N, 2) array");
  std::vector<Vec2> p(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = {a.at(i, 0), a.at(i, 1)};
  return p;
}

Mat3 homography(const Points& p_desired, const Points& p_current, const std::optional<Mat3>& K) {
  std::vector<Vec2> d = points(p_desired, "p_desired"), c = points(p_current, "p_current");
  if (d.size() != c.size())
    throw InputError("", "p_current", std::to_string(c.size()) + " points",
                     std::to_string(d.size()) + " points, one per desired point");
  if (K) {  // pixels -> normalised co-ordinates m = A^-1 p (4.8)
    const Mat3 Kinv = K->inverse();
    for (auto* set : {&d, &c})
      for (Vec2& p : *set) p = (Kinv * p.homogeneous()).hnormalized();
  }
  const auto fit = geometry::fitHomographyDlt(d, c);
  if (!fit) throw InputError("", "points", "", std::string("points a homography can be fitted to: ") +
                                                   std::string(fit.message()));
  return fit->H;
}

py::dict tsai(const Mat3& H, const std::optional<Mat3>& K) {
  Mat3 Hn = H;
  if (K) Hn = K->inverse() * H * *K;  // a pixel homography -> normalised
  if (!Hn.allFinite()) throw InputError("", "H", "non-finite entries", "a finite 3 x 3 homography");
  const Eigen::JacobiSVD<Mat3> svd(Hn);
  if (!(svd.singularValues()[1] > 0)) throw InputError("", "H", "rank below 2", "a homography of rank 3");
  const auto dec = geometry::decomposeHomographyTsai(geometry::normaliseHomography(Hn));
  if (!dec) throw InputError("", "H", "", std::string("a decomposable homography: ") + std::string(dec.message()));
  py::list candidates;
  for (const auto& c : dec->candidates()) {
    py::dict d;
    d["R"] = Mat3(c.cRd);
    d["t_over_d"] = Vec3(c.ctd_over_d);
    d["n"] = Vec3(c.n_d);
    candidates.append(d);
  }
  py::dict out;
  out["candidates"] = candidates;
  out["multiplicity"] = dec->multiplicity;
  out["sigma"] = Vec3(dec->sigma);
  out["normal_observable"] = dec->normal_observable;
  return out;
}

using Frame = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

py::dict track(const py::iterable& frames, int max_features, int window, int levels, bool x84) {
  tracking::TrackerOptions opt;
  opt.max_features = max_features;
  opt.window = window;
  opt.levels = levels;
  opt.x84 = x84;
  tracking::Tracker tracker(opt);
  std::vector<double> pos;
  std::vector<bool> tracked;
  std::size_t n = 0, count = 0;
  for (const py::handle& h : frames) {
    const Frame f = Frame::ensure(h);
    if (!f || f.ndim() != 2)
      throw InputError("", "frames", "frame " + std::to_string(count), "a 2-D (H x W) uint8 grey image");
    const cv::Mat m(static_cast<int>(f.shape(0)), static_cast<int>(f.shape(1)), CV_8UC1,
                    const_cast<std::uint8_t*>(f.data()));
    if (count == 0) {
      tracker.start(m);
      n = tracker.features().size();
    } else {
      if (m.size() != tracker.imageSize())
        throw InputError("", "frames", "frame " + std::to_string(count), "frames of the first frame's size");
      py::gil_scoped_release release;
      tracker.track(m);
    }
    for (const auto& feat : tracker.features()) {
      pos.push_back(feat.position_px.x());
      pos.push_back(feat.position_px.y());
      tracked.push_back(feat.tracked());
    }
    ++count;
  }
  py::array_t<double> p({count, n, std::size_t{2}});
  std::copy(pos.begin(), pos.end(), p.mutable_data());
  py::array_t<bool> t({count, n});
  std::copy(tracked.begin(), tracked.end(), t.mutable_data());
  py::dict out;
  out["positions"] = p;
  out["tracked"] = t;
  return out;
}

/// The frames `seahold render SCENARIO` writes, as one (frames, H, W) uint8 array.
py::array_t<std::uint8_t> render(const std::string& path) {
  const scene::RenderScenario sc = scene::loadRenderScenario(path);
  const scene::Renderer renderer(sc.options);
  Rng noise = Rng::stream(sc.noise_seed, "sensor noise");
  const int n = sc.trajectory.frames;
  py::array_t<std::uint8_t> out;
  cv::Mat frame;
  for (int k = 0; k < n; ++k) {
    {
      py::gil_scoped_release release;
      renderer.render(sc.trajectory.poseAt(k), frame, sc.noise ? &noise : nullptr, sc.trajectory.timeAt(k));
    }
    if (k == 0) out = py::array_t<std::uint8_t>({std::size_t(n), std::size_t(frame.rows), std::size_t(frame.cols)});
    SEAHOLD_CHECK(frame.isContinuous() && frame.type() == CV_8UC1, "the renderer gives continuous grey frames");
    std::copy(frame.data, frame.data + frame.total(), out.mutable_data() + std::size_t(k) * frame.total());
  }
  return out;
}

}  // namespace

void defineVision(py::module_& m) {
  m.def("homography", &homography, py::arg("p_desired"), py::arg("p_current"), py::arg("K") = py::none(),
        "The homography H mapping the desired points to the current ones (m_c ~ H m_d), by the normalised DLT "
        "(4.31)-(4.32), scaled so that its middle singular value is 1 with positive depths (A11). Points are "
        "(N, 2) arrays, N >= 4, normalised co-ordinates; with K (3 x 3 intrinsics) they are pixels and H is the "
        "normalised homography. Raises InputError for too few, degenerate or non-finite points.");
  m.def("tsai", &tsai, py::arg("H"), py::arg("K") = py::none(),
        "Tsai's decomposition (4.3.3) of a homography H = R + (t/d) n^T: a dict with 'candidates' (a list of "
        "dicts R, t_over_d, n: every motion that explains H), 'multiplicity', 'sigma' (H's singular values) and "
        "'normal_observable'. H is normalised; with K it is a pixel homography, K^-1 H K is decomposed.");
  m.def("track", &track, py::arg("frames"), py::arg("max_features") = 20, py::arg("window") = 21,
        py::arg("levels") = 1, py::arg("x84") = true,
        "Runs the Shi-Tomasi-Kanade tracker (chapter 5) over frames, a list or generator of H x W uint8 images: "
        "selects features in the first and tracks them (X84 monitor unless x84=False). Returns a dict with "
        "'positions' (frames x features x 2, pixels; last known position once lost) and 'tracked' "
        "(frames x features, bool).");
  m.def("render", &render, py::arg("path"),
        "Renders the camera trajectory of a render scenario (YAML: seabed, lamp, water, sensor, marine_snow, "
        "trajectory), the frames `seahold render` writes as PNG, as one (frames, H, W) uint8 array. Raises "
        "InputError for a bad scenario.");
}

}  // namespace seahold::python

// A Python callable as a seahold control law, and the Observation it is called with.
#include <memory>

#include <fmt/format.h>

#include "bindings.hpp"
#include "seahold/core/error.hpp"

namespace seahold::python {

namespace {

/// What a Python law sees in one period. One object per run, re-pointed each period; the arrays
/// it returns are copies, so a law may keep them.
struct Observation {
  const sim::LawInputs* in = nullptr;
  bool state = false;  ///< the law asked for the true state

  const sim::LawInputs& inputs() const {
    if (!in) throw py::value_error("a seahold.Observation is valid only during the law's call");
    return *in;
  }
  const geometry::PlanarMotionEstimate& estimate() const {
    const auto& i = inputs();
    if (!i.est) throw py::attribute_error("no image estimate: the law was run with law_input='state'");
    return *i.est;
  }
  py::array_t<double> points(bool desired, bool pixels, bool visible_only) const {
    const sim::Correspondences& obs = inputs().obs;
    std::vector<double> v;
    v.reserve(obs.size() * 2);
    for (std::size_t k = 0; k < obs.size(); ++k) {
      if (visible_only && !obs.visible[k]) continue;
      const Vec2& p = pixels ? (desired ? obs.pixel_star[k] : obs.pixel[k]) : (desired ? obs.m_star[k] : obs.m[k]);
      v.push_back(p.x());
      v.push_back(p.y());
    }
    return matrixArray(v, 2);
  }
};

class PythonLaw final : public sim::ControlLaw {
 public:
  PythonLaw(py::handle fn, bool state) : fn_(fn), state_(state) {}

  core::Result<sim::ControlOutput> update(const sim::LawInputs& in) override {
    py::gil_scoped_acquire gil;
    try {
      if (!obs_) obs_ = std::make_unique<py::object>(py::cast(Observation{nullptr, state_}));
      Observation& o = obs_->cast<Observation&>();
      o.in = &in;
      struct Unset {  // the observation is not valid after the call, whatever happens
        Observation& o;
        ~Unset() { o.in = nullptr; }
      } unset{o};
      const py::object r = fn_(*obs_);
      return output(r);
    } catch (py::error_already_set& e) {
      throw sim::LawError(e.what());
    } catch (const std::exception& e) {
      throw sim::LawError(e.what());
    }
  }

  ~PythonLaw() override {
    if (obs_) {
      py::gil_scoped_acquire gil;
      obs_.reset();
    }
  }

 private:
  static sim::ControlOutput output(const py::object& r) {
    sim::ControlOutput out;
    py::object demand = r;
    if (py::isinstance<py::dict>(r)) {
      const py::dict d = r.cast<py::dict>();
      if (!d.contains("demand")) throw sim::LawError("the law returned a dict without 'demand'");
      demand = d["demand"];
      if (d.contains("e")) out.e = vector<6>(d["e"], "'e' (the task function, 6 values)");
      if (d.contains("integral")) out.integral = vector<6>(d["integral"], "'integral' (6 values)");
    }
    out.demand = vector<4>(demand, "a thrust demand [u v w r] (4 values)");
    return out;
  }

  template <int N>
  static Eigen::Matrix<double, N, 1> vector(const py::handle& h, const char* what) {
    Eigen::Matrix<double, N, 1> v;
    // Fast path: a tuple or list of N Python numbers (no array made).
    if ((PyTuple_Check(h.ptr()) || PyList_Check(h.ptr())) && PySequence_Fast_GET_SIZE(h.ptr()) == N) {
      PyObject** items = PySequence_Fast_ITEMS(h.ptr());
      bool all_numbers = true;
      for (int k = 0; k < N && all_numbers; ++k) {
        v[k] = PyFloat_AsDouble(items[k]);
        if (v[k] == -1.0 && PyErr_Occurred()) {
          PyErr_Clear();
          all_numbers = false;
        }
      }
      if (all_numbers) {
        if (!v.allFinite()) throw sim::LawError(fmt::format("the law returned a non-finite value in {}", what));
        return v;
      }
    }
    try {
      const py::array_t<double, py::array::c_style | py::array::forcecast> a =
          py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
      if (!a || a.size() != N) throw std::runtime_error("size");
      for (int k = 0; k < N; ++k) v[k] = a.data()[k];
    } catch (const std::exception&) {
      throw sim::LawError(fmt::format("the law returned {}, expected {}",
                                      py::repr(h).cast<std::string>(), what));
    }
    if (!v.allFinite())
      throw sim::LawError(fmt::format("the law returned a non-finite value in {}", what));
    return v;
  }

  py::handle fn_;
  bool state_;
  std::unique_ptr<py::object> obs_;  // the Observation, made on the first call (with the GIL)
};

}  // namespace

sim::LawEntry pythonLawEntry(py::handle law, const std::string& input) {
  if (!PyCallable_Check(law.ptr()))
    throw InputError("", "law", py::repr(law).cast<std::string>(), "a callable law(observation) -> command");
  sim::LawNeeds needs;
  if (input == "decomposed") needs.input = sim::LawInput::DecomposedHomography;
  else if (input == "homography") needs.input = sim::LawInput::Homography;
  else if (input == "state") needs.input = sim::LawInput::TrueState;
  else throw InputError("", "law_input", input, "one of decomposed, homography, state");
  const bool state = needs.input == sim::LawInput::TrueState;
  return {"python", needs, [law, state](const io::Scenario&) { return std::make_unique<PythonLaw>(law, state); }};
}

void defineLaw(py::module_& m) {
  py::class_<Observation>(m, "Observation",
                          "What a Python control law receives each control period (valid during the call only; "
                          "the arrays it returns are copies). Normalised image co-ordinates m = A^-1 p (4.8).")
      .def_property_readonly("features", [](const Observation& o) { return o.points(false, false, true); },
                             "Current normalised points of the visible features, shape (N, 2).")
      .def_property_readonly("features_desired", [](const Observation& o) { return o.points(true, false, true); },
                             "Desired normalised points of the same visible features, shape (N, 2).")
      .def_property_readonly("pixels", [](const Observation& o) { return o.points(false, true, false); },
                             "Current pixel of every feature (its desired pixel where not visible), shape (M, 2).")
      .def_property_readonly("pixels_desired", [](const Observation& o) { return o.points(true, true, false); },
                             "Desired pixel of every feature, shape (M, 2).")
      .def_property_readonly("visible",
                             [](const Observation& o) {
                               const auto& v = o.inputs().obs.visible;
                               py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
                               for (std::size_t k = 0; k < v.size(); ++k) a.mutable_data()[k] = v[k] != 0;
                               return a;
                             },
                             "Whether each feature is in view, shape (M,).")
      .def_property_readonly("num_visible", [](const Observation& o) { return o.inputs().obs.num_visible; },
                             "Features in view.")
      .def_property_readonly("H", [](const Observation& o) { return Mat3(o.estimate().H); },
                             "The estimated homography D -> C (normalised, middle singular value 1), 3 x 3.")
      .def_property_readonly("det_H", [](const Observation& o) { return o.estimate().det_H; },
                             "det H = d_c / d*, the ratio of the current to the desired distance to the plane.")
      .def_property_readonly("R", [](const Observation& o) { return Mat3(o.estimate().motion.cRd); },
                             "Tsai's decomposition: the rotation cRd, D -> C (identity with law_input='homography').")
      .def_property_readonly("t_over_d", [](const Observation& o) { return Vec3(o.estimate().motion.ctd_over_d); },
                             "Tsai's decomposition: ctd / d*, the translation of D in C over the desired distance.")
      .def_property_readonly("n", [](const Observation& o) { return Vec3(o.estimate().motion.n_d); },
                             "Tsai's decomposition: the unit plane normal n_d in D.")
      .def_property_readonly("Z_ratio", [](const Observation& o) { return o.estimate().Z_ratio; },
                             "Z / Z* of the controlled point (6.6).")
      .def_property_readonly("m", [](const Observation& o) { return Vec2(o.estimate().m); },
                             "The controlled point now, normalised.")
      .def_property_readonly("m_star", [](const Observation& o) { return Vec2(o.estimate().m_star); },
                             "The controlled point in the desired image, normalised.")
      .def_property_readonly("num_inliers", [](const Observation& o) { return o.estimate().num_inliers; },
                             "Points the homography fit kept.")
      .def_property_readonly("position_error",
                             [](const Observation& o) {
                               if (!o.state) throw py::attribute_error("the true state is given with law_input='state'");
                               return Vec2(o.inputs().position_error_W);
                             },
                             "True horizontal position minus the station, Earth frame, m (law_input='state').")
      .def_property_readonly("velocity",
                             [](const Observation& o) {
                               if (!o.state) throw py::attribute_error("the true state is given with law_input='state'");
                               return Vec2(o.inputs().velocity_W);
                             },
                             "True horizontal velocity, Earth frame, m/s (law_input='state').")
      .def_property_readonly("dstar_factor", [](const Observation& o) { return o.inputs().dstar_factor; },
                             "A dstar fault's factor on the law's d* (1 without that fault).");
}

}  // namespace seahold::python

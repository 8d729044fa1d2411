// seahold.Simulation: a run stepped from Python one control period at a time. The loop
// (sim::runScenario) runs in a worker thread that pauses after sensing each period (on_sense),
// before the law; step() hands it the period's command (or none: the scenario's law) and waits
// for the next period's sensing. The worker never touches Python objects.
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "bindings.hpp"
#include "seahold/core/error.hpp"
#include "seahold/sim/run.hpp"

namespace seahold::python {

namespace {

class Simulation {
 public:
  explicit Simulation(ScenarioHandle h) : h_(std::move(h)) {
    const sim::LawEntry* builtin = sim::laws().find(io::toString(h_.scenario.control.scheme));
    SEAHOLD_CHECK(builtin != nullptr, "the scenario's law is registered");
    builtin_ = builtin;
    entry_ = {"step", builtin->needs, [this](const io::Scenario& sc) -> std::unique_ptr<sim::ControlLaw> {
                return std::make_unique<SteppedLaw>(*this, builtin_->make(sc));
              }};
    reset();
  }
  ~Simulation() { stopWorker(); }
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void reset() {
    py::gil_scoped_release release;
    stopWorker();
    std::unique_lock lock(mu_);
    phase_ = Phase::Running;
    stop_ = false;
    error_ = nullptr;
    outcome_.reset();
    worker_ = std::thread([this] { work(); });
    cv_.wait(lock, [this] { return phase_ != Phase::Running; });
    rethrow();
  }

  void step(const std::optional<Vec4>& command) {
    if (command && !command->allFinite()) throw InputError("", "command", "non-finite", "a finite [u v w r]");
    py::gil_scoped_release release;
    std::unique_lock lock(mu_);
    if (phase_ == Phase::Done) throw py::stop_iteration("the run has ended (see Simulation.summary); reset() restarts it");
    command_ = command;
    phase_ = Phase::Running;
    cv_.notify_all();
    cv_.wait(lock, [this] { return phase_ != Phase::Running; });
    rethrow();
  }

  double time() const { return t_; }
  bool done() const { return phase_ == Phase::Done; }
  py::dict state() const {
    py::dict d;
    d["eta"] = eta_;
    d["nu"] = nu_;
    return d;
  }
  py::array_t<double> features() const { return matrixArray(features_, 2); }
  py::object image() const {
    if (!image_) return py::none();
    // The frame copied at the pause (the renderer reuses its buffer), handed over without another
    // copy: the array holds a reference to the cv::Mat's buffer.
    auto* m = new cv::Mat(*image_);
    py::capsule owner(m, [](void* p) { delete static_cast<cv::Mat*>(p); });
    return py::array_t<std::uint8_t>({m->rows, m->cols}, {static_cast<py::ssize_t>(m->step[0]), py::ssize_t{1}},
                                     m->data, owner);
  }
  py::object summary() const {
    if (!outcome_) return py::none();
    return parseJson(sim::summaryJson(*outcome_, h_.scenario.name));
  }

 private:
  enum class Phase { Running, Paused, Done };

  /// The scenario's law, or the command step() was given for this period.
  class SteppedLaw final : public sim::ControlLaw {
   public:
    SteppedLaw(Simulation& s, std::unique_ptr<sim::ControlLaw> builtin) : s_(s), builtin_(std::move(builtin)) {}
    core::Result<sim::ControlOutput> update(const sim::LawInputs& in) override {
      auto out = builtin_->update(in);  // the law keeps its own state (PID integral) either way
      if (s_.command_) {
        sim::ControlOutput o = out ? *out : sim::ControlOutput{};
        o.demand = *s_.command_;
        return o;
      }
      return out;
    }

   private:
    Simulation& s_;
    std::unique_ptr<sim::ControlLaw> builtin_;
  };

  void work() {
    sim::RunOptions opt;
    opt.law = &entry_;
    opt.stop = &stop_;
    opt.on_sense = [this](const sim::SensedPeriod& p) {
      std::unique_lock lock(mu_);
      t_ = p.t_s;
      eta_ = p.state.eta;
      nu_ = p.state.nu;
      features_.clear();
      for (std::size_t i = 0; i < p.obs.size(); ++i)
        if (p.obs.visible[i]) features_.insert(features_.end(), {p.obs.pixel[i].x(), p.obs.pixel[i].y()});
      // A fresh buffer each period: an image() handed out earlier keeps its own (shared, counted).
      if (p.image) frame_ = p.image->clone();
      image_ = p.image ? &frame_ : nullptr;
      command_.reset();
      phase_ = Phase::Paused;
      cv_.notify_all();
      cv_.wait(lock, [this] { return phase_ == Phase::Running || stop_; });
    };
    std::optional<sim::Outcome> outcome;
    std::exception_ptr error;
    try {
      outcome = sim::runScenario(h_.scenario, opt);
    } catch (...) {
      error = std::current_exception();
    }
    std::unique_lock lock(mu_);
    outcome_ = outcome;
    error_ = error;
    phase_ = Phase::Done;
    cv_.notify_all();
  }

  void stopWorker() {
    if (!worker_.joinable()) return;
    {
      std::unique_lock lock(mu_);
      stop_ = true;
      cv_.notify_all();
    }
    worker_.join();
  }

  void rethrow() {
    if (error_) {
      auto e = error_;
      error_ = nullptr;
      std::rethrow_exception(e);
    }
  }

  ScenarioHandle h_;
  const sim::LawEntry* builtin_ = nullptr;
  sim::LawEntry entry_;
  std::thread worker_;
  std::mutex mu_;
  std::condition_variable cv_;
  Phase phase_ = Phase::Done;
  std::atomic<bool> stop_{false};
  std::exception_ptr error_;
  std::optional<Vec4> command_;
  std::optional<sim::Outcome> outcome_;
  // the paused period
  double t_ = 0.0;
  Vec6 eta_ = Vec6::Zero(), nu_ = Vec6::Zero();
  std::vector<double> features_;
  cv::Mat frame_;
  const cv::Mat* image_ = nullptr;
};

}  // namespace

void defineSimulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation",
                         "A closed-loop run stepped one control period at a time. After construction or reset() "
                         "the loop is paused at t = 0, after sensing and before the law; step() runs one period.")
      .def(py::init([](const py::object& scenario) {
             return std::make_unique<Simulation>(resolveScenario(scenario, {}));
           }),
           py::arg("scenario"), "A Simulation of a Scenario or a preset name, paused at t = 0.")
      .def("reset", &Simulation::reset, "Restarts the run from its initial state, paused at t = 0.")
      .def("step", &Simulation::step, py::arg("command") = py::none(),
           "Runs one control period: with command (a thrust demand [u v w r], the thruster mapping's input) in "
           "place of the scenario's law for this period, else with the law; pauses at the next period. A period "
           "without a fresh measurement holds the last command, as the loop does. Raises StopIteration once the "
           "run has ended (summary then holds its outcome).")
      .def_property_readonly("time", &Simulation::time, "Simulated time of the paused period, s.")
      .def_property_readonly("state", &Simulation::state,
                             "The true state at time: {'eta': x y z (m) roll pitch yaw (rad), Earth frame; "
                             "'nu': u v w (m/s) p q r (rad/s), body frame}.")
      .def_property_readonly("done", &Simulation::done, "Whether the run has ended.")
      .def_property_readonly("summary", &Simulation::summary,
                             "summary.json's keys once the run has ended, else None.")
      .def("features", &Simulation::features, "Pixel positions of the features in view now, shape (N, 2).")
      .def("image", &Simulation::image,
           "The rendered frame of this period as an H x W uint8 array (None for an ideal-point scenario); it "
           "shares the copy taken at the pause, no further copy.");
}

}  // namespace seahold::python

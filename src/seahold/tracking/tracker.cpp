#include "seahold/tracking/tracker.hpp"

#include "seahold/core/error.hpp"

namespace seahold::tracking {
namespace {

const TrackerOptions& validated(const TrackerOptions& options) {
  if (const auto problem = options.validate()) {
    throw InputError("tracker options", "", "", *problem);
  }
  return options;
}

}  // namespace

std::optional<std::string> TrackerOptions::validate() const {
  if (auto p = selection().validate()) return p;
  if (auto p = klt().validate()) return p;
  if (!(x84_k > 0.0)) return "x84_k = " + std::to_string(x84_k) + ", expected > 0";
  if (!(x84_min_mad >= 0.0)) return "x84_min_mad = " + std::to_string(x84_min_mad) + ", expected >= 0";
  if (affine_max_iterations < 1)
    return "affine_max_iterations = " + std::to_string(affine_max_iterations) + ", expected >= 1";
  if (!(affine_epsilon_px > 0.0))
    return "affine_epsilon_px = " + std::to_string(affine_epsilon_px) + ", expected > 0";
  return std::nullopt;
}

SelectionOptions TrackerOptions::selection() const {
  return {.max_features = max_features,
          .window = window,
          .block = selection_block == 0 ? window : selection_block,
          .min_distance = min_distance,
          .grid = grid,
          .per_cell = per_cell,
          .quality_level = quality_level,
          .min_eigen = min_eigen,
          .border = 2};
}

KltOptions TrackerOptions::klt() const {
  return {.window = window,
          .levels = levels,
          .max_iterations = max_iterations,
          .epsilon_px = epsilon_px,
          .min_eigen = min_eigen,
          .max_residual = max_residual,
          .photometric_normalisation = photometric_normalisation};
}

AffineFitOptions TrackerOptions::affine() const {
  return {.window = window,
          .max_iterations = affine_max_iterations,
          .epsilon = affine_epsilon_px,
          .photometric_normalisation = photometric_normalisation};
}

Tracker::Tracker(const TrackerOptions& options) : options_(validated(options)), klt_(options_.klt()) {}

void Tracker::lose(Feature& f, LossReason reason) {
  f.status = FeatureStatus::lost;
  f.reason = reason;
  f.lost_frame = summary_.frame;
  ++summary_.n_lost;
}

const FrameSummary& Tracker::start(const cv::Mat& first) {
  SEAHOLD_CHECK(first.type() == CV_8UC1, "Tracker::start needs an 8-bit grey image");
  summary_ = FrameSummary{};
  size_ = first.size();
  prev_.build(first, options_.levels);
  const auto& selected = selector_.select(first, options_.selection());
  features_.clear();
  templates_.assign(selected.size(), AffineTemplate{});
  for (std::size_t i = 0; i < selected.size(); ++i) {
    Feature f;
    f.id = static_cast<int>(i);
    f.first_px = f.position_px = selected[i].position_px;
    f.min_eigen = selected[i].min_eigen;
    features_.push_back(f);
    if (options_.x84) makeAffineTemplate(first, f.first_px, options_.window, templates_[i]);
  }
  residuals_.reserve(features_.size());
  monitored_.reserve(features_.size());
  scratch_.reserve(features_.size());
  summary_.n_tracked = static_cast<int>(features_.size());
  started_ = true;
  return summary_;
}

const FrameSummary& Tracker::track(const cv::Mat& frame) {
  SEAHOLD_CHECK(started_, "Tracker::track before start");
  SEAHOLD_CHECK(frame.type() == CV_8UC1, "Tracker::track needs an 8-bit grey image");
  SEAHOLD_CHECK(frame.size() == size_, "Tracker::track: the frame's size differs from the first frame's");
  ++summary_.frame;
  summary_.n_lost = 0;
  summary_.x84 = X84Result{};
  cur_.build(frame, options_.levels);

  for (Feature& f : features_) {
    if (!f.tracked()) continue;
    const KltResult r = klt_.track(prev_, cur_, f.position_px, f.position_px);
    f.iterations = r.iterations;
    if (!r.tracked()) {
      lose(f, r.reason);
      continue;
    }
    f.position_px = r.position_px;
  }

  if (options_.x84) {
    residuals_.clear();
    monitored_.clear();
    const AffineFitOptions affine = options_.affine();
    for (std::size_t i = 0; i < features_.size(); ++i) {
      Feature& f = features_[i];
      AffineTemplate& t = templates_[i];
      if (!f.tracked() || !t.valid) continue;
      t.d = f.position_px;  // warm start: the translational estimate, the last deformation
      const AffineFitResult fit = fitAffine(cur_.level(0), t, affine);
      if (!fit.inside) {
        lose(f, LossReason::left_image);
        continue;
      }
      f.residual = fit.residual;
      residuals_.push_back(fit.residual);
      monitored_.push_back(static_cast<int>(i));
    }
    summary_.x84 = x84Rule(residuals_, options_.x84_k, options_.x84_min_mad, scratch_);
    for (std::size_t k = 0; k < monitored_.size(); ++k) {
      if (isX84Outlier(summary_.x84, residuals_[k])) {
        lose(features_[static_cast<std::size_t>(monitored_[k])], LossReason::x84_outlier);
      }
    }
  }

  summary_.n_tracked = 0;
  for (const Feature& f : features_) summary_.n_tracked += f.tracked() ? 1 : 0;
  prev_.swap(cur_);
  return summary_;
}

}  // namespace seahold::tracking

#pragma once
// The tracker study: seahold's perception against the OpenCV pipeline a user would write, at the
// same feature count, on sequences made from real photographs (tracker_study/photo_sequence.hpp)
// seen by a moving camera through murky water: slow and fast motion, a dimming lamp, roll about
// the optical axis, altitude and tilt changes, on gravel, grass and a repetitive brick wall.
//
// For every sequence and pipeline: the mean and maximum transfer error of the frame-0 -> frame-k
// homography (over a 9 x 7 grid of frame-0 pixels, averaged over the frames with an estimate, and
// the worst over them), the frames estimated, refused (no homography, with a reason) and wrong
// (an estimate more than 5 px off on average: the failure a user cannot see), and the features
// selected and still tracked at the end. Pipelines: seahold with its `track` defaults, seahold's
// thesis tracker (20 features, one level, no photometric normalisation: the tracker before this
// study), and OpenCV at each one's feature count.
//
// Files: <out>/tracker_study.csv (one row per sequence and pipeline) and <out>/reproduction-tracker.md (a section of reproduction.md).
// Deterministic for a given seed.
#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "seahold/tracking/tracker.hpp"

namespace seahold::experiments {

struct TrackerStudyOptions {
  std::filesystem::path out_dir = "docs";
  bool quick = false;  ///< 12 frames per sequence instead of 60
  int jobs = 2;
  unsigned long long seed = 1;
  const std::atomic<bool>* stop = nullptr;
};

struct PipelineScore {
  std::string pipeline;
  int features_start = 0, features_end = 0;
  int frames = 0;  ///< frames after the first
  int estimated = 0, refused = 0, wrong = 0;
  double mean_error_px = 0.0;  ///< mean over the estimated frames of the grid's mean error
  double max_error_px = 0.0;   ///< worst grid error over the estimated frames
  std::string first_refusal;   ///< the reason of the first refused frame, if any
};

struct TrackerStudyRow {
  std::string photo, motion;
  std::vector<PipelineScore> scores;  ///< in the order of trackerStudyPipelines()
};

struct TrackerStudyReport {
  std::vector<TrackerStudyRow> rows;
  std::string markdown;
  std::string brief;
};

/// seahold's perception as `seahold track` configures it by default.
tracking::TrackerOptions trackDefaults();
/// The tracker of the thesis (R4.1-R4.3): 20 features, 21 x 21, one level, X84 on.
tracking::TrackerOptions thesisTrackerOptions();

/// Runs the study and writes its files. Throws seahold::InputError if a photograph is missing.
TrackerStudyReport reproduceTrackerStudy(const TrackerStudyOptions& options);

}  // namespace seahold::experiments

#pragma once
// The vehicle's displacement from the station as the homography measures it: Tsai's motion
// (cRd, ctd/d*) and the distance d* of the plane in the desired view give the current camera's
// pose in the desired (station) camera frame D,
//   dRc = cRd^T,   dtc = -cRd^T ctd = -cRd^T (ctd/d*) d*        (4.3)
// and, camera = body (A3), the vehicle's pose in the Earth frame wMc = wMd dMc.
#include "seahold/core/pose.hpp"
#include "seahold/geometry/tsai_decomposition.hpp"

namespace seahold::sim {

/// dMc from the estimated motion and d* (m, > 0).
Pose stationDisplacement(const geometry::PlanarMotion& motion, double dstar_m);

}  // namespace seahold::sim

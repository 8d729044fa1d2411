// Uses the installed seahold package: fits the homography of a known plane motion (4.36) and
// runs a short closed-loop simulation of a built-in preset. Exit code 0 when both agree with
// what they should give.
#include <cmath>
#include <cstdio>
#include <vector>

#include "seahold/geometry/homography.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/sim/run.hpp"

int main() {
  using namespace seahold;
  const Mat3 R = Eigen::AngleAxisd(0.1, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 t_over_d(0.05, -0.02, 0.01), n = Vec3::UnitZ();
  const Mat3 H_true = geometry::homographyFromMotion(R, t_over_d, n);
  std::vector<Vec2> m_d{{-0.3, -0.2}, {0.3, -0.2}, {0.3, 0.25}, {-0.3, 0.2}, {0.05, 0.1}}, m_c;
  for (const Vec2& m : m_d) m_c.push_back(geometry::transferPoint(H_true, m));
  const auto fit = geometry::fitHomographyDlt(m_d, m_c);
  const double err = fit ? (fit->H - geometry::normaliseHomography(H_true, m_d)).norm() : INFINITY;
  std::printf("homography error %.3g\n", err);

  const io::Scenario sc = io::loadScenario({.preset = "ch6-run1", .sets = {"duration=20"}});
  const sim::Outcome o = sim::runScenario(sc);
  std::printf("%s: %s, %ld periods\n", sc.name.c_str(), sim::toString(o.status).c_str(), o.steps);
  return err < 1e-9 && o.status == sim::Status::Undecided && o.steps == 101 ? 0 : 1;
}

#pragma once
// Interaction matrices of image-based (2-D) and 2 1/2 D visual servoing (R5.1-R5.3).
//
// Conventions (A3, A12), stated once for the whole module:
//  - C is the current camera frame, D the desired camera frame (the camera at the start);
//    the camera frame is the body frame: x forward (image x), y starboard (image y), z down
//    along the optical axis.
//  - nu_s = [v; w] is the camera twist expressed in C: v the velocity of C's origin, w its
//    angular velocity, both in C. A point fixed in the scene, expressed in C, then moves as
//        M_dot = -v - w x M = [-I  [M]x] nu_s                                         (6.8)
//  - A task e has an interaction matrix L with e_dot = L nu_s.
//  - cRd rotates D-vectors into C. The rotation task is Omega l = theta-u of dRc = cRd^T
//    (Omega in [0, pi]); dRc evolves as d/dt dRc = dRc [w]x.
//  - Normalised image co-ordinates m = (x, y) = (X/Z, Y/Z), metres per metre (A7).
#include <optional>
#include <span>

#include "seahold/core/types.hpp"

namespace seahold::servo {

using Mat26 = Eigen::Matrix<double, 2, 6>;
using MatX6 = Eigen::Matrix<double, Eigen::Dynamic, 6>;

/// Point interaction matrix for normalised co-ordinates (1.3 written for f = 1, i.e. 7.3):
///     [ -1/Z   0    x/Z   x y    -(1 + x^2)   y ]
///     [  0   -1/Z   y/Z   1+y^2  -x y        -x ]
/// so that [x_dot y_dot] = L nu_s. Z (m) is the depth of the point in C; precondition Z > 0.
Mat26 pointInteraction(double x, double y, double Z);

/// The 2n x 6 matrix stacking pointInteraction for each point s_i with depth Z_i (1.3, 7.3).
/// Precondition: s.size() == Z.size(), every Z_i > 0.
MatX6 stackedPointInteraction(std::span<const Vec2> s, std::span<const double> Z);

/// Translational block of (7.3) for the centre of gravity when only v_x, v_y act (7.5):
/// L = -I / Z_g, so that s_g_dot = L [v_x v_y]. Precondition Z_g > 0.
Eigen::Matrix2d cogInteraction(double Z_g);

/// Rotational block of the 2 1/2 D interaction matrix, as corrected by A12:
///     d(Omega l)/dt = L_w w,   L_w = I + (Omega/2) [l]x + beta [l]x^2,
///     beta = 1 - sinc(Omega) / sinc^2(Omega/2)                                      (6.2)
/// ((6.2) prints -Omega/2 and drops the [l]x^2.) Its diagonal is 1 - beta (1 - l_i^2).
/// Written in thetaU = Omega l so that Omega = 0 needs no axis: (Omega/2)[l]x = [thetaU]x / 2
/// and beta [l]x^2 = (beta / Omega^2) [thetaU]x^2 with beta / Omega^2 -> 1/12 as Omega -> 0.
/// det L_w = 1 / sinc^2(Omega/2) (6.4): regular for Omega in [0, pi].
Mat3 rotationInteraction(const Vec3& thetaU);

/// L_w^-1 = I - (Omega/2) sinc^2(Omega/2) [l]x + (1 - sinc(Omega)) [l]x^2, the corrected (6.21);
/// L_w^-1 (Omega l) = Omega l.
Mat3 rotationInteractionInverse(const Vec3& thetaU);

/// The 2 1/2 D interaction matrix (6.12) of e = [x - x*, y - y*, ln(Z/Z*), Omega l] (6.14):
///     L = [ L_v  L_vw ]   L_v  = [-1/Z 0 x/Z; 0 -1/Z y/Z; 0 0 -1/Z]     (6.7)
///         [ 0    L_w  ]   L_vw = [xy -(1+x^2) y; 1+y^2 -xy -x; -y x 0]   (6.10)
/// with L_w from rotationInteraction (A12). m = (x, y) is the controlled point now, Z > 0 its
/// depth in C (Z = rho d*, 6.13), thetaU = Omega l of dRc.
Mat6 twoHalfDInteraction(const Vec2& m, double Z, const Vec3& thetaU);

/// Interaction matrix of the tilt-compensated task (A9; derivation in task_function.hpp)
///     e = [x_v - x*, y_v - y*, ln(d_c / d*), 0, 0, psi],
/// where V is the virtual level camera at C's origin with dRv = Rz(psi), vRc = Ry(theta) Rx(phi)
/// (dRc = Rz(psi) Ry(theta) Rx(phi), ZYX as in core/rotation.hpp), m_v = (x_v, y_v) the
/// controlled point seen from V at depth Z_v, n_c the plane normal in C and d_c the distance
/// from C to the plane. With v_v = vRc v and psi_dot = (sin(phi) q + cos(phi) r) / cos(theta):
///     rows 1-2: pointInteraction(m_v, Z_v) applied to [vRc v; psi_dot e_z]
///     row 3   : [-n_c^T / d_c, 0 0 0]       (d/dt d_c = -n_c^T v)
///     rows 4-5: zero (roll and pitch are not regulated)
///     row 6   : [0 0 0, 0, sin(phi)/cos(theta), cos(phi)/cos(theta)]
/// Preconditions: Z_v > 0, d_c > 0, |cos(theta)| > 0.
Mat6 tiltCompensatedInteraction(const Vec2& m_v, double Z_v, const Mat3& vRc, const Vec3& n_c, double d_c,
                                double phi, double theta);

/// Selection of the controllable d.o.f. nu_r = [u v w r] (surge, sway, heave, yaw rate):
/// nu_s = J_r nu_r (6.22), J_r = columns 1, 2, 3 and 6 of I_6 (6.23).
Mat64 reductionMatrix();

/// L_r = L J_r (6.24), six rows by four columns: the columns 1, 2, 3 and 6 of L. For the
/// thesis task its last column is [y, -x, 0, L_w(0,2), L_w(1,2), L_w(2,2)], which corrects
/// the printed (6.25) as A12 does for (6.12).
Mat64 reducedInteraction(const Mat6& L);

/// L_r^+ = (L_r^T L_r)^-1 L_r^T (6.27). nullopt when L_r is rank deficient: its smallest
/// singular value is below rcond times its largest (or all are zero).
std::optional<Mat46> reducedPseudoInverse(const Mat64& L_r, double rcond = 1e-10);

}  // namespace seahold::servo

// nsnt/sim/model/chain.hpp - exact (double) kinematics of a non-Standard N-Trailer.
//
// After M. M. Michalek, "Cascade-like modular tracking controller for
// non-Standard N-Trailers", Sec. II: eq. (2) every segment is a unicycle,
// eq. (3) u_i = J_i(beta_i) u_{i-1}, eq. (4) its inverse, footnote 1 the
// jackknife condition v_{i-1} v_i < 0. This is the simulator's truth and is
// written independently of the firmware's float kinematics on purpose.
//
// Conventions: segment 0 is the tractor, segment N the guidance trailer;
// beta_i = theta_{i-1} - theta_i is stored at index i-1; twists and poses of
// segments at index i. Angles in rad (continuous), lengths in m, global frame.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace nsnt::sim {

// One trailer's geometry.
struct Trailer {
    double L_m = 0.0;             // hitch joint i to the axle midpoint of trailer i [m], > 0
    double Lh_m = 0.0;            // axle midpoint of segment i-1 to joint i [m]; > 0 when the joint is behind it
    double joint_limit_rad = 0.0; // |beta_i| at which the controller stops [rad], (0, pi]; 0: none
};

// The trailer chain; element [i-1] is trailer i. Sized once at setup.
using Chain = std::vector<Trailer>;

// u = [omega v]^T of one segment: [rad/s, m/s], body frame, forward positive.
using Twist = Eigen::Vector2d;

// Posture of one segment.
struct Pose {
    double theta_rad = 0.0; // body heading, global frame, continuous [rad]
    double x_m = 0.0;       // axle midpoint, global frame [m]
    double y_m = 0.0;       // [m]
};

// Returns J_i(beta) of eq. (3) for trailer t.
Eigen::Matrix2d J(const Trailer &t, double beta_rad);

// Returns J_i^-1(beta) of eq. (4) for trailer t (needs Lh != 0, assumption A1).
Eigen::Matrix2d J_inv(const Trailer &t, double beta_rad);

// Fills u_out[0..N] with every segment's twist for tractor twist u0:
// u_out[0] = u0, u_out[i] = J_i(beta_i) u_out[i-1]. u_out holds chain.size()+1 entries.
void propagate(const Chain &chain, const double *beta_rad, const Twist &u0, Twist *u_out);

// Returns how many articulations i have v_{i-1} v_i < 0 (jackknife, footnote 1),
// given u[0..N] as propagate() fills it.
int jackknife_count(std::size_t n_trailers, const Twist *u);

// Fills poses_out[0..N] (tractor first) from the guidance pose q_N and the
// joint angles: theta_{i-1} = theta_i + beta_i, joint i = P_i + L_i e(theta_i),
// P_{i-1} = joint i + Lh_i e(theta_{i-1}).
void segment_poses(const Chain &chain, const double *beta_rad, const Pose &q_N, Pose *poses_out);

// Returns the position [m] of joint i (1-based) computed from segment i (the trailer behind it).
Eigen::Vector2d joint_from_trailer(const Trailer &t, const Pose &trailer_pose);

// Returns the position [m] of joint i computed from segment i-1 (the segment ahead of it).
Eigen::Vector2d joint_from_leader(const Trailer &t, const Pose &leader_pose);

// Returns the spectral norm of a 2x2 matrix (its largest singular value).
double spectral_norm(const Eigen::Matrix2d &m);

// Returns ||J^_1^-1(beta_1) ... J^_N^-1(beta_N)||_2 for the controller's model:
// the gain from the outer-loop command Phi to the tractor command u_0 (eq. 20).
// It grows like prod L_i/|Lh_i| and is what limits N in practice.
double amplification(const Chain &model, const double *beta_rad);

} // namespace nsnt::sim

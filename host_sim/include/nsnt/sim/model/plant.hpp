// nsnt/sim/model/plant.hpp - the kinematic plant: exact N-trailer kinematics, eq. (5),
// integrated with RK4 under a zero-order hold of the tractor command.
//
// Model: M. M. Michalek, "Cascade-like modular tracking controller for
// non-Standard N-Trailers", eq. (5): beta_i_dot = omega_{i-1} - omega_i and
// q_N_dot = G(q_N) u_N with u_N = J_N ... J_1 u_0. Ideal wheels: the commanded
// tractor twist is realised exactly. Double precision, independent of the
// firmware's float kinematics: this is the truth the controller is checked against.
#pragma once

#include "nsnt/sim/model/chain.hpp"

#include <Eigen/Core>

#include <vector>

namespace nsnt::sim {

class Plant {
public:
    // Returns a plant for chain controlled at rate_hz; one period is integrated in
    // ceil(1000 / rate_hz) (at least 1) RK4 steps, so a step is at most 1 ms.
    Plant(Chain chain, double rate_hz);

    // Sets the state to beta(0) = beta_rad (N entries) and q_N(0) = q_N, time 0.
    void reset(const std::vector<double> &beta_rad, const Pose &q_N);

    // Advances one control period [t_k, t_k + 1/rate) with u0 held constant (ZOH).
    void step_period(const Twist &u0);

    // Advances by duration_s with u0 held, in n_steps equal RK4 steps (>= 1).
    void advance(const Twist &u0, double duration_s, int n_steps);

    // Writes q_dot = S(q) u0 of eq. (5) for state q (size N+3) into q_dot.
    void derivative(const Eigen::VectorXd &q, const Twist &u0, Eigen::VectorXd &q_dot) const;

    // Fills u_out[0..N] with every segment's twist under tractor twist u0 at the current shape.
    void segment_twists(const Twist &u0, Twist *u_out) const;

    // Fills poses_out[0..N] (tractor first) with every segment's posture now.
    void segment_poses(Pose *poses_out) const;

    // Returns the guidance pose q_N = [theta_N x_N y_N] now.
    Pose guidance_pose() const;

    // Returns a pointer to beta_1..beta_N [rad] now (valid until the next step).
    const double *beta_rad() const { return q_.data(); }

    // Returns the full state q = [beta_1..beta_N theta_N x_N y_N] (rad, rad, m, m; global frame).
    const Eigen::VectorXd &state() const { return q_; }

    // Returns the simulated time [s] since reset.
    double time_s() const { return time_s_; }

    // Returns N.
    std::size_t n_trailers() const { return chain_.size(); }

    // Returns the true chain.
    const Chain &chain() const { return chain_; }

    // Returns how many RK4 steps one control period takes.
    int substeps() const { return substeps_; }

    // Returns the RK4 step [s] used by step_period().
    double step_s() const { return period_s_ / substeps_; }

    // Returns the control period 1/rate [s].
    double period_s() const { return period_s_; }

private:
    // One RK4 step of length h_s with u0 held.
    void rk4_step(const Twist &u0, double h_s);

    // derivative() on raw arrays (q and q_dot of N+3 entries), the tractor twist
    // as (omega_0 [rad/s], v_0 [m/s]).
    void derivative_of(const double *q, double omega_0_radps, double v_0_mps, double *q_dot) const;

    // One joint of the chain as the derivative uses it.
    struct Joint {
        double minus_Lh_over_L; // -Lh_i / L_i [-]
        double L_m;             // L_i [m]
        double Lh_m;            // Lh_i [m]
    };

    Chain chain_;
    double period_s_;     // 1/rate [s]
    int substeps_;        // RK4 steps per control period
    long periods_ = 0;    // control periods done since reset
    double time_s_ = 0.0; // simulated time [s]
    Eigen::VectorXd q_;   // [beta_1..beta_N [rad], theta_N [rad], x_N [m], y_N [m]], global frame
    // RK4 stages and the twist scratch: sized once so a step never allocates.
    Eigen::VectorXd k1_, k2_, k3_, k4_, tmp_;
    std::vector<Joint> joints_; // from chain_, one per trailer
};

} // namespace nsnt::sim

// The kinematic plant (paper eq. 5) under a zero-order hold; see nsnt/sim/model/plant.hpp.
#include "nsnt/sim/model/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace nsnt::sim {

namespace {

// Returns the RK4 steps per period that keep a step <= 1 ms. The small tolerance
// keeps rates like 100 Hz at exactly 10 steps despite rounding in 1000/rate.
int substeps_for(double rate_hz) {
    const double ideal = 1000.0 / rate_hz;
    return std::max(1, static_cast<int>(std::ceil(ideal - 1e-9)));
}

} // namespace

Plant::Plant(Chain chain, double rate_hz)
    : chain_(std::move(chain)), period_s_(1.0 / rate_hz), substeps_(substeps_for(rate_hz)) {
    if (chain_.empty() || !(rate_hz > 0.0)) {
        throw std::invalid_argument("Plant: needs at least one trailer and a positive rate");
    }
    const Eigen::Index n = static_cast<Eigen::Index>(chain_.size()) + 3;
    q_ = Eigen::VectorXd::Zero(n);
    k1_ = k2_ = k3_ = k4_ = tmp_ = Eigen::VectorXd::Zero(n);
    for (const Trailer &t : chain_) {
        joints_.push_back(Joint{-t.Lh_m / t.L_m, t.L_m, t.Lh_m});
    }
}

void Plant::reset(const std::vector<double> &beta_rad, const Pose &q_N) {
    if (beta_rad.size() != chain_.size()) {
        throw std::invalid_argument("Plant::reset: beta has the wrong length");
    }
    const Eigen::Index n = static_cast<Eigen::Index>(chain_.size());
    for (Eigen::Index i = 0; i < n; ++i) {
        q_(i) = beta_rad[static_cast<std::size_t>(i)];
    }
    q_(n) = q_N.theta_rad;
    q_(n + 1) = q_N.x_m;
    q_(n + 2) = q_N.y_m;
    periods_ = 0;
    time_s_ = 0.0;
}

void Plant::derivative(const Eigen::VectorXd &q, const Twist &u0, Eigen::VectorXd &q_dot) const {
    derivative_of(q.data(), u0(0), u0(1), q_dot.data());
}

void Plant::derivative_of(const double *q, double omega_0_radps, double v_0_mps, double *q_dot) const {
    // u_i = J(beta_i) u_{i-1} (chain.cpp's joint matrix, term by term in the same
    // order, so the result is the same to the last bit): [-Lh/L cos, sin/L; Lh sin, cos].
    const std::size_t n = joints_.size();
    double omega_radps = omega_0_radps;
    double v_mps = v_0_mps;
    for (std::size_t i = 0; i < n; ++i) {
        const Joint &j = joints_[i];
        const double c = std::cos(q[i]);
        const double s = std::sin(q[i]);
        const double omega_next_radps = j.minus_Lh_over_L * c * omega_radps + s / j.L_m * v_mps;
        const double v_next_mps = j.Lh_m * s * omega_radps + c * v_mps;
        q_dot[i] = omega_radps - omega_next_radps;
        omega_radps = omega_next_radps;
        v_mps = v_next_mps;
    }
    const double theta_N = q[n];
    q_dot[n] = omega_radps;
    q_dot[n + 1] = v_mps * std::cos(theta_N);
    q_dot[n + 2] = v_mps * std::sin(theta_N);
}

void Plant::rk4_step(const Twist &u0, double h_s) {
    // Element by element as the vector expressions q + (h/2) k1, ..., q + (h/6)(k1 + 2 k2 + 2 k3 + k4).
    const std::size_t size = joints_.size() + 3;
    const double w = u0(0);
    const double v = u0(1);
    double *q = q_.data();
    double *k1 = k1_.data();
    double *k2 = k2_.data();
    double *k3 = k3_.data();
    double *k4 = k4_.data();
    double *tmp = tmp_.data();
    const double half_h_s = 0.5 * h_s;
    derivative_of(q, w, v, k1);
    for (std::size_t i = 0; i < size; ++i) {
        tmp[i] = q[i] + half_h_s * k1[i];
    }
    derivative_of(tmp, w, v, k2);
    for (std::size_t i = 0; i < size; ++i) {
        tmp[i] = q[i] + half_h_s * k2[i];
    }
    derivative_of(tmp, w, v, k3);
    for (std::size_t i = 0; i < size; ++i) {
        tmp[i] = q[i] + h_s * k3[i];
    }
    derivative_of(tmp, w, v, k4);
    const double sixth_h_s = h_s / 6.0;
    for (std::size_t i = 0; i < size; ++i) {
        q[i] += sixth_h_s * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

void Plant::step_period(const Twist &u0) {
    const double h_s = step_s();
    for (int s = 0; s < substeps_; ++s) {
        rk4_step(u0, h_s);
    }
    ++periods_;
    // Time from the period count, so that it does not drift over long runs.
    time_s_ = static_cast<double>(periods_) * period_s_;
}

void Plant::advance(const Twist &u0, double duration_s, int n_steps) {
    const int steps = std::max(1, n_steps);
    const double h_s = duration_s / steps;
    for (int s = 0; s < steps; ++s) {
        rk4_step(u0, h_s);
    }
    time_s_ += duration_s;
}

void Plant::segment_twists(const Twist &u0, Twist *u_out) const {
    propagate(chain_, q_.data(), u0, u_out);
}

void Plant::segment_poses(Pose *poses_out) const {
    nsnt::sim::segment_poses(chain_, q_.data(), guidance_pose(), poses_out);
}

Pose Plant::guidance_pose() const {
    const Eigen::Index k = static_cast<Eigen::Index>(chain_.size());
    return Pose{q_(k), q_(k + 1), q_(k + 2)};
}

} // namespace nsnt::sim

// The vision system's frames; see nsnt/sim/sensors/camera.hpp.
#include "nsnt/sim/sensors/camera.hpp"

#include "nsnt/sim/model/angles.hpp"
#include "saturate.hpp"

#include <algorithm>
#include <cmath>

namespace nsnt::sim {

double wrap_pi(double angle_rad) {
    const double w = std::remainder(angle_rad, kTwoPi);
    return w <= -kPi ? w + kTwoPi : w;
}

Camera::Camera(const CameraConfig &config, std::uint64_t seed)
    : cfg_(config), noise_(seed, RandomStream::camera_noise), latency_(seed, RandomStream::camera_latency),
      dropout_(seed, RandomStream::camera_dropout), outlier_(seed, RandomStream::camera_outlier), ring_(kInFlight) {}

bool Camera::in_dropout_window(double t_s) const {
    for (const CameraDropout &d : cfg_.dropouts) {
        if (t_s >= d.start_s && t_s < d.start_s + d.duration_s) {
            return true;
        }
    }
    return false;
}

void Camera::capture(std::int64_t t_us, const Pose &true_pose) {
    const std::int64_t due_us =
        detail::saturated_count(std::round(static_cast<double>(next_frame_) * 1e6 / cfg_.rate_hz));
    if (t_us < due_us) {
        return;
    }
    ++next_frame_;
    ++stats_.captured;
    // Every stream advances by the same amount for every frame, whatever is
    // decided: one source's settings never shift another source's numbers.
    const double drop_u = dropout_.uniform01();
    double delay_s = cfg_.latency_s;
    if (cfg_.jitter_distribution == JitterDistribution::uniform) {
        delay_s += cfg_.jitter_s * (2.0 * latency_.uniform01() - 1.0);
    } else {
        delay_s += cfg_.jitter_s * std::clamp(latency_.normal(), -3.0, 3.0);
    }
    const double n_x = noise_.normal(), n_y = noise_.normal(), n_theta = noise_.normal();
    const double out_u = outlier_.uniform01(), out_dir = outlier_.uniform01(), out_head = outlier_.uniform01();

    const double t_s = static_cast<double>(t_us) * 1e-6;
    if (in_dropout_window(t_s)) {
        ++stats_.dropped_window;
        return;
    }
    if (drop_u < cfg_.dropout_probability) {
        ++stats_.dropped_random;
        return;
    }
    if (count_ == ring_.size()) {
        ++stats_.dropped_overflow;
        return;
    }
    CameraFrame f;
    f.capture_us = t_us;
    f.delivery_us =
        std::max(last_delivery_us_, t_us + detail::saturated_count(std::round(std::max(0.0, delay_s) * 1e6)));
    last_delivery_us_ = f.delivery_us;
    f.pose.x_m = true_pose.x_m + cfg_.sigma_position_m * n_x;
    f.pose.y_m = true_pose.y_m + cfg_.sigma_position_m * n_y;
    double theta_rad = true_pose.theta_rad + cfg_.sigma_heading_rad * n_theta;
    if (out_u < cfg_.outlier_probability) {
        // A wrong blob or a reflection: the pose is off by the magnitude in any direction.
        const double dir_rad = kTwoPi * out_dir;
        f.pose.x_m += cfg_.outlier_magnitude_m * std::cos(dir_rad);
        f.pose.y_m += cfg_.outlier_magnitude_m * std::sin(dir_rad);
        theta_rad += cfg_.outlier_heading_rad * (2.0 * out_head - 1.0);
        f.outlier = true;
        ++stats_.outliers;
    }
    f.pose.theta_rad = wrap_pi(theta_rad);
    ring_[(head_ + count_) % ring_.size()] = f;
    ++count_;
}

bool Camera::pop_delivered(std::int64_t t_us, CameraFrame &frame) {
    if (count_ == 0 || ring_[head_].delivery_us > t_us) {
        return false;
    }
    frame = ring_[head_];
    head_ = (head_ + 1) % ring_.size();
    --count_;
    ++stats_.delivered;
    return true;
}

} // namespace nsnt::sim

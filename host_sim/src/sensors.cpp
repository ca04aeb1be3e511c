// The measurements the realistic mode takes of the driven plant; see nsnt/sim/sensors/sensors.hpp.
#include "nsnt/sim/sensors/sensors.hpp"

#include <cmath>

namespace nsnt::sim {

Sensors::Sensors(const Scenario &scenario, std::uint64_t seed)
    : wheel_encoder_(scenario.realistic.sensors.wheel_counts_per_rev), camera_(scenario.realistic.sensors.camera, seed),
      garble_(seed, RandomStream::encoder_garble) {
    const SensorConfig &s = scenario.realistic.sensors;
    joints_.reserve(scenario.vehicle.size());
    for (std::size_t i = 0; i < scenario.vehicle.size(); ++i) {
        joints_.emplace_back(s.joint_bits, i < s.joint_offsets_rad.size() ? s.joint_offsets_rad[i] : 0.0);
    }
}

void Sensors::reset(const DrivenPlant &plant) {
    fast_right_ = period_right_ = wheel_encoder_.count(plant.right().wheel_angle_rad());
    fast_left_ = period_left_ = wheel_encoder_.count(plant.left().wheel_angle_rad());
}

WheelSpeeds Sensors::fast_wheel_speeds(const DrivenPlant &plant, double dt_s) {
    return speeds_since(plant, dt_s, fast_right_, fast_left_);
}

WheelSpeeds Sensors::period_wheel_speeds(const DrivenPlant &plant, double dt_s) {
    return speeds_since(plant, dt_s, period_right_, period_left_);
}

WheelSpeeds Sensors::speeds_since(const DrivenPlant &plant, double dt_s, std::int64_t &right, std::int64_t &left) {
    const std::int64_t r = read_counter(counter_right_, plant.right().wheel_angle_rad());
    const std::int64_t l = read_counter(counter_left_, plant.left().wheel_angle_rad());
    // Both counts saturate at 2^53 (WheelEncoder::count), a fault's offset is
    // far below that: the difference cannot overflow.
    const double q = wheel_encoder_.rad_per_count() / dt_s;
    const WheelSpeeds w{static_cast<double>(r - right) * q, static_cast<double>(l - left) * q};
    right = r;
    left = l;
    return w;
}

void Sensors::set_wheel_fault(WheelSide side, std::optional<EncoderFault> mode) {
    WheelCounter &c = side == WheelSide::right ? counter_right_ : counter_left_;
    if (mode == EncoderFault::stuck && c.fault != EncoderFault::stuck) {
        c.frozen = side == WheelSide::right ? fast_right_ : fast_left_;
    }
    c.fault = mode;
}

std::int64_t Sensors::read_counter(WheelCounter &c, double wheel_angle_rad) {
    const std::int64_t truth = wheel_encoder_.count(wheel_angle_rad);
    if (!c.fault) {
        return truth - c.lost;
    }
    if (*c.fault == EncoderFault::stuck) {
        c.lost = truth - c.frozen;
        return c.frozen;
    }
    // Garbled: noise on the quadrature lines, up to half a 16-bit counter either way.
    const auto offset = static_cast<std::int64_t>(std::floor(garble_.uniform(-32768.0, 32768.0)));
    return truth - c.lost + offset;
}

void Sensors::read_joints(const double *beta_rad, double *out_rad) const {
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        out_rad[i] = joints_[i].read(beta_rad[i]);
    }
}

} // namespace nsnt::sim

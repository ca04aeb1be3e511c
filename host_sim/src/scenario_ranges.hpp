// scenario_ranges.hpp - the plausible range of every physical parameter of a
// scenario file, declared once: the parsers refuse a value outside it (at its
// file, line and key), docs/scenarios.md lists it in each table row with its
// reason, and tests/host_sim/extreme_test.cpp runs scenarios at its edges.
// A range is wide enough for every real vehicle the controller could drive
// and narrow enough that no product, power or float conversion of the
// simulator or the firmware overflows. Internal to nsnt_sim.
#pragma once

#include "nsnt/sim/model/angles.hpp"
#include "number_format.hpp"

#include <string>

namespace nsnt::sim::detail {

// A closed range [lo, hi], or (lo, hi] when lo_open; of |x| when magnitude.
struct Range {
    double lo;
    double hi;
    const char *unit; // as the message prints it after the bounds ("m", "rad/s"); "" when dimensionless
    bool lo_open = false;
    bool magnitude = false;
};

// Returns true when value lies in range.
inline bool in_range(double value, const Range &range) {
    const double x = range.magnitude ? (value < 0.0 ? -value : value) : value;
    const bool above_lo = range.lo_open ? x > range.lo : x >= range.lo;
    return above_lo && x <= range.hi;
}

// The geometry of the vehicle (trailer lengths L, |Lh|, wheel radius, track
// width): a laboratory model to a truck-sized vehicle [m].
inline constexpr Range kVehicleLengthM{1e-3, 50.0, "m"};
// A hitching offset: as long as a vehicle length, either sign; 0 is assumption A1's error [m].
inline constexpr Range kHitchOffsetM{1e-3, 50.0, "m", false, true};
// The largest gain of a chain, prod_i max(1, L_i/|Lh_i|, |Lh_i|/L_i): the
// norm of the inverse chain at beta = 0 (docs/architecture.md, "What limits
// N") or of the forward one. Every measurement error reaches the tractor
// multiplied by it: at 10^12 a 14-bit joint encoder's step (0.38 mrad) asks
// for 4*10^8 rad/s, which no vehicle drives; beyond about 10^30 the
// firmware's float cascade overflows outright.
inline constexpr double kMaxChainGain = 1e12;

// Where the reference and the vehicle are: a float resolves 61 um at 1 km,
// still finer than the camera's 1 mm; beyond it the controller's own
// positions lose the precision that tracking needs [m].
inline constexpr Range kPositionM{-1000.0, 1000.0, "m"};
// A Lissajous amplitude: half the positions' span [m].
inline constexpr Range kAmplitudeM{0.0, 1000.0, "m"};
// A Lissajous angular frequency: down to a 63 ms path period, faster than any vehicle follows [rad/s].
inline constexpr Range kPathFrequencyRadps{-100.0, 100.0, "rad/s"};
// A phase or heading: one turn either way holds every direction [rad].
inline constexpr Range kAngleRad{-kTwoPi, kTwoPi, "rad"};
// A joint angle at t = 0: up to folded flat against its neighbour [rad].
inline constexpr Range kJointAngleRad{-kPi, kPi, "rad"};
// A line reference's speed: 180 km/h, a truck on a motorway [m/s].
inline constexpr Range kPathSpeedMps{0.0, 50.0, "m/s", true};
// omega_m of the velocity scaling block: 0 disables it; 1000 rad/s is about
// 9,500 rpm at the wheel, beyond any geared drive [rad/s].
inline constexpr Range kWheelSpeedLimitRadps{0.0, 1000.0, "rad/s"};
// The outer-loop gains: four or more orders of magnitude beyond the paper's
// (k0 = 90, xi = 1) and the defaults; a larger gain makes the sampled loop
// unstable at any rate the parser admits.
inline constexpr Range kGainK0Pm2{0.0, 1e6, "1/m^2", true};
inline constexpr Range kGainXi{0.0, 100.0, "", true};
inline constexpr Range kGainKxPs{0.0, 1e4, "1/s", true};
inline constexpr Range kGainKyPm2{0.0, 1e6, "1/m^2", true};
inline constexpr Range kGainKthetaPm{0.0, 1e4, "1/m", true};

// The drives: from a small DC motor to a truck's traction motor.
inline constexpr Range kResistanceOhm{1e-3, 1000.0, "ohm"};
inline constexpr Range kInductanceH{1e-6, 1.0, "H"};
inline constexpr Range kTorqueConstantNmpA{1e-4, 10.0, "N m/A"};
inline constexpr Range kRotorInertiaKgm2{1e-9, 10.0, "kg m^2"};
inline constexpr Range kNoLoadCurrentA{0.0, 100.0, "A"};
inline constexpr Range kVoltageV{1.0, 1000.0, "V"};
inline constexpr Range kCurrentLimitA{1e-3, 10000.0, "A"};
// Motor turns per wheel turn: a 1:10 step-up to a 1000:1 reduction.
inline constexpr Range kGearRatio{0.1, 1000.0, ""};
// Below 1 % a gearbox is seized, not a drive.
inline constexpr Range kGearEfficiency{0.01, 1.0, ""};
inline constexpr Range kGearInertiaKgm2{0.0, 1.0, "kg m^2"};
// A 40 t truck with its trailers, with margin [kg].
inline constexpr Range kMassKg{0.0, 100000.0, "kg"};
inline constexpr Range kWheelInertiaKgm2{0.0, 1000.0, "kg m^2"};

// The camera: down to one frame per 100 s [Hz] (the upper bound is drives.wheel_loop_hz).
inline constexpr double kMinCameraRateHz = 0.01;
// A camera noise beyond 10 m is no position measurement [m].
inline constexpr Range kCameraSigmaM{0.0, 10.0, "m"};
inline constexpr Range kCameraSigmaRad{0.0, kPi, "rad"};
inline constexpr Range kOutlierMagnitudeM{0.0, 1000.0, "m"};

// The firmware's wheel PI: 1000 V per rad/s saturates any supply at a
// thousandth of a rad/s of error [V/(rad/s)], [V/rad].
inline constexpr Range kWheelKpVperRadps{0.0, 1000.0, "V/(rad/s)", true};
inline constexpr Range kWheelKiVperRad{0.0, 1e6, "V/rad"};

// The estimator's gates: a gate wider than the workspace gates nothing [m], [rad], [m/s].
inline constexpr Range kGatePositionM{0.0, 1000.0, "m", true};
inline constexpr Range kGateHeadingRad{0.0, kPi, "rad", true};
inline constexpr Range kGateGrowthMps{0.0, 100.0, "m/s"};
// The camera-silence timeout and the stop ramp: up to an hour [s].
inline constexpr Range kEstimatorTimeS{0.0, 3600.0, "s", true};

// A verdict threshold on the position error (metrics.verdict): an error wider
// than the workspace's half-span tells nothing about tracking [m].
inline constexpr Range kVerdictPositionM{0.0, 1000.0, "m", true};

// Returns "[lo, hi] unit" or "(lo, hi] unit" for a message.
inline std::string range_text(const Range &range) {
    std::string text = (range.lo_open ? "(" : "[") + g9_text(range.lo) + ", " + g9_text(range.hi) + "]";
    return *range.unit == '\0' ? text : text + " " + range.unit;
}

} // namespace nsnt::sim::detail

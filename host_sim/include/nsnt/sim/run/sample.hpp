// nsnt/sim/run/sample.hpp - what one control period of a run produced: the true
// plant state at t_k, the reference and command the firmware used, and the
// derived errors. One trace.csv row is one PeriodSample; which member goes to
// which column and LCM field is declared once, in nsnt/sim/run/record.hpp.
#pragma once

#include "nsnt/sim/model/chain.hpp"

extern "C" {
#include "nsnt/config.h"
}

#include <array>
#include <cstddef>
#include <cstdint>

namespace nsnt::sim {

struct PeriodSample {
    long k = 0;                  // control period index
    double t_s = 0.0;            // t_k = k / rate [s]
    Pose ref;                    // q_Nr(t_k) the firmware used [rad, m, m], global frame
    double omega_Nr_radps = 0.0; // u_Nr(t_k) [rad/s]
    double v_Nr_mps = 0.0;       // [m/s]
    Pose q_N;                    // true guidance pose at t_k [rad, m, m], global frame
    std::size_t n_trailers = 0;
    std::array<double, NSNT_MAX_TRAILERS> beta_rad{}; // true beta_1..beta_N at t_k [rad]
    double omega_0_radps = 0.0;     // tractor command applied over [t_k, t_k+1), after scaling [rad/s]
    double v_0_mps = 0.0;           // [m/s]
    double omega_0_raw_radps = 0.0; // cascade output before scaling (eq. 20) [rad/s]
    double v_0_raw_mps = 0.0;       // [m/s]
    double scale = 1.0;             // velocity scaling factor s >= 1
    double wheel_right_radps = 0.0; // wheel speed commands [rad/s]
    double wheel_left_radps = 0.0;
    double e_theta_rad = 0.0;          // theta_Nr - theta_N, not wrapped [rad]
    double e_x_m = 0.0;                // x_Nr - x_N [m]
    double e_y_m = 0.0;                // y_Nr - y_N [m]
    double e_pos_m = 0.0;              // hypot(e_x, e_y) [m]
    int jackknife = 0;                 // articulations of the true plant with v_{i-1} v_i < 0
    std::uint16_t faults = 0;          // NSNT_FAULT_* bits of the period
    double amplification = 0.0;        // ||J^_1^-1 ... J^_N^-1||_2 of the model at the true beta
    int status = 0;                    // nsnt_status_t of the control step
    double stop_factor = 1.0;          // controlled-stop ramp, 1 normally
    std::uint16_t target_faults = 0;   // NSNT_TARGET_FAULT_* latched in the fast loop (realistic)
    double drive_factor = 1.0;         // the fast loop's stop ramp, 0 with the drives cut (realistic)
    std::uint32_t camera_accepted = 0; // firmware counters since start (0 in ideal mode)
    std::uint32_t camera_rejected = 0;

    // --- Realistic mode only (ideal mode leaves these at their defaults) ---
    bool realistic = false; // true when the sensors and wheel loops below were simulated
    Pose q_N_est;           // the firmware's pose estimate the controller used [rad, m, m]
    std::array<double, NSNT_MAX_TRAILERS> beta_meas_rad{}; // joint angles as the encoders reported [rad]
    double wheel_meas_right_radps = 0.0;                   // wheel speeds as the firmware measured them [rad/s]
    double wheel_meas_left_radps = 0.0;
    double wheel_true_right_radps = 0.0; // true wheel speeds at t_k [rad/s]
    double wheel_true_left_radps = 0.0;
    double voltage_right_V = 0.0; // wheel PI output at the end of the period [V]
    double voltage_left_V = 0.0;
    double current_right_A = 0.0; // motor current at the end of the period [A]
    double current_left_A = 0.0;
    int camera_samples = 0;          // camera poses delivered to the firmware in this period
    Pose camera_pose;                // the last of them, as measured (noise, outliers) [rad, m, m]
    double camera_capture_t_s = 0.0; // when its image was taken [s]
    bool camera_outlier = false;     // it was generated as an outlier (ground truth of the sensor model)
};

// Receives every period of a run as it happens (trace writer, progress, tests).
class PeriodObserver {
public:
    virtual ~PeriodObserver() = default;
    // Called once per control period, in order; must not throw.
    virtual void on_period(const PeriodSample &sample) = 0;
};

} // namespace nsnt::sim

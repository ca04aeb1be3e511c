// can_loop_test.cpp - the realistic closed loop over the simulated CAN bus
// (docs/can.md, "The SIL on the bus"): every refused frame counted at the end
// it reached, a bus outage ending in the link-loss stop, a camera silence
// ending in the controlled stop, the operator's re-arm, start and parameter
// writes, all through the firmware's link, codec and operator state machine.
// Thresholds are measured figures (printed as [ figures ]) with margins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "nsnt/sim/run/runner.hpp"
#include "nsnt/sim/scenario.hpp"

extern "C" {
#include "nsnt/can/messages.h"
#include "nsnt/fast_loop.h"
#include "nsnt/hal_host_can.h"
#include "nsnt/telemetry.h"
}

namespace {

using namespace nsnt::sim;

Scenario load_ea(double duration_s) {
    const ParseResult p = load_scenario(std::string(NSNT_SCENARIO_DIR) + "/EA.yaml");
    if (!p.ok()) {
        ADD_FAILURE() << p.error.str();
        return {};
    }
    Scenario s = *p.scenario;
    s.duration_s = duration_s;
    s.steady_from_s = std::min(s.steady_from_s, duration_s / 2.0);
    return s;
}

RunResult run_realistic(const Scenario &s) {
    RunOptions o;
    o.mode = Mode::realistic;
    o.keep_samples = true;
    return run(s, o);
}

OperatorAction action(double at_s, OperatorCommand c) {
    OperatorAction a;
    a.at_s = at_s;
    a.command = c;
    return a;
}

// Sums a per-message count over the messages one node sends.
template <typename Get>
long sum_from(const RunResult &r, nsnt_can_node_t sender, Get get) {
    long n = 0;
    for (const auto &[id, m] : r.realistic.can.bus.by_id) {
        const int16_t mi = nsnt_can_message_index(id);
        if (mi >= 0 && nsnt_can_messages[mi].sender == sender) {
            n += get(m);
        }
    }
    return n;
}

long dsp_refused(const RunResult &r, const std::string &key) {
    for (const auto &[k, n] : r.realistic.can.dsp_refused) {
        if (k == key) {
            return n;
        }
    }
    ADD_FAILURE() << "no refusal key " << key;
    return -1;
}

// Returns the first sample at or after t_s with a target fault bit set, or nullptr.
const PeriodSample *first_with(const RunResult &r, std::uint16_t bit, double from_s) {
    for (const PeriodSample &p : r.samples) {
        if (p.t_s >= from_s && (p.target_faults & bit) != 0u) {
            return &p;
        }
    }
    return nullptr;
}

double tractor_speed_mps(const Scenario &s, const PeriodSample &p) {
    return 0.5 * s.tractor.wheel_radius_m * std::fabs(p.wheel_true_right_radps + p.wheel_true_left_radps);
}

TEST(CanLoop, EveryCorruptedFrameIsRefusedByItsCrcAndCounted) {
    Scenario s = load_ea(120.0);
    s.realistic.can.bus.corruption_rate = 0.01;
    const RunResult r = run_realistic(s);
    ASSERT_TRUE(r.completed);
    const long to_dsp = sum_from(r, NSNT_CAN_NODE_PC, [](const CanIdStats &m) { return m.corrupted; });
    const long to_pc = sum_from(r, NSNT_CAN_NODE_DSP, [](const CanIdStats &m) { return m.corrupted; });
    std::printf("[ figures ] 1 %% corruption: %ld frames to the DSP and %ld to the PC corrupted; steady max %.3f mm, "
                "estimate rms %.3f mm\n",
                to_dsp, to_pc, r.metrics.position_max_steady_m * 1e3, r.realistic.estimate_position_rms_m * 1e3);
    ASSERT_GT(to_dsp, 50);
    ASSERT_GT(to_pc, 500);
    // CRC-8 SAE J1850 detects every single-bit error: each one refused, none taken.
    EXPECT_EQ(dsp_refused(r, "crc"), to_dsp);
    EXPECT_EQ(r.realistic.can.pc.refused[NSNT_CAN_ERR_CRC], to_pc);
    // The DSP reports its count in telemetry_rejects (the last frame the PC decoded).
    EXPECT_LE(static_cast<long>(r.realistic.can.pc.dsp_rejected_crc), to_dsp);
    EXPECT_GE(static_cast<long>(r.realistic.can.pc.dsp_rejected_crc), to_dsp - 2);
    // A camera half lost to its CRC leaves its twin unpaired; the run still tracks.
    EXPECT_GT(dsp_refused(r, "camera_unpaired"), 0);
    EXPECT_LT(r.metrics.position_max_steady_m, 1.0e-3);
    EXPECT_EQ(r.metrics.fault_periods, 0);
}

TEST(CanLoop, EveryReplayedFrameIsRefusedByItsCounter) {
    Scenario s = load_ea(60.0);
    s.realistic.can.bus.replay_rate = 0.01;
    const RunResult r = run_realistic(s);
    ASSERT_TRUE(r.completed);
    const long to_dsp = sum_from(r, NSNT_CAN_NODE_PC, [](const CanIdStats &m) { return m.replayed; });
    const long to_pc = sum_from(r, NSNT_CAN_NODE_DSP, [](const CanIdStats &m) { return m.replayed; });
    std::printf("[ figures ] 1 %% replay: %ld frames to the DSP and %ld to the PC replayed\n", to_dsp, to_pc);
    ASSERT_GT(to_dsp, 20);
    ASSERT_GT(to_pc, 200);
    EXPECT_EQ(dsp_refused(r, "counter_repeat"), to_dsp);
    EXPECT_EQ(r.realistic.can.pc.refused[NSNT_CAN_ERR_COUNTER_REPEAT], to_pc);
    EXPECT_EQ(dsp_refused(r, "crc"), 0);
    EXPECT_EQ(r.metrics.fault_periods, 0);
}

TEST(CanLoop, LostFramesAreRiddenThrough) {
    Scenario s = load_ea(120.0);
    s.realistic.can.bus.loss_rate = 0.02;
    const RunResult r = run_realistic(s);
    ASSERT_TRUE(r.completed);
    const long lost = sum_from(r, NSNT_CAN_NODE_PC, [](const CanIdStats &m) { return m.lost; });
    std::printf("[ figures ] 2 %% loss: %ld frames to the DSP lost, %ld camera halves unpaired; steady max %.3f mm\n",
                lost, dsp_refused(r, "camera_unpaired"), r.metrics.position_max_steady_m * 1e3);
    ASSERT_GT(lost, 100);
    // Up to two frames of a message in a row may go: the counter window takes the step.
    EXPECT_LE(dsp_refused(r, "counter_stale"), 1);
    EXPECT_EQ(dsp_refused(r, "crc"), 0);
    EXPECT_LT(r.metrics.position_max_steady_m, 1.0e-3);
    EXPECT_EQ(r.metrics.fault_periods, 0);
    EXPECT_EQ(first_with(r, 0xFFFFu, 0.5), nullptr) << "no target fault after the start";
}

TEST(CanLoop, ABusOutageStopsTheVehicleAndTheReArmResumes) {
    // The cable is pulled at 30 s for 2 s; the operator re-arms at 35 s.
    Scenario s = load_ea(45.0);
    s.realistic.can.bus.outages = {CanOutage{30.0, 2.0}};
    s.realistic.can.operator_script.push_back(action(35.0, OperatorCommand::rearm));
    const RunResult r = run_realistic(s);
    ASSERT_TRUE(r.completed);
    const PeriodSample *lost = first_with(r, NSNT_TARGET_FAULT_LINK_LOST, 0.0);
    ASSERT_NE(lost, nullptr) << "the heartbeat loss latched no stop";
    // The last heartbeat_pc went at 29.9 s: 300 ms later the link is lost.
    EXPECT_GT(lost->t_s, 30.15);
    EXPECT_LT(lost->t_s, 30.35);
    double at_rest_s = -1.0, moving_again_s = -1.0;
    for (const PeriodSample &p : r.samples) {
        if (p.t_s > lost->t_s && p.t_s < 35.0 && at_rest_s < 0.0 && tractor_speed_mps(s, p) < 1e-3) {
            at_rest_s = p.t_s;
        }
        if (p.t_s > 35.0 && p.t_s < 34.99 + 0.05) {
            EXPECT_EQ(p.target_faults & NSNT_TARGET_FAULT_LINK_LOST, 0u) << "re-armed at " << p.t_s;
        }
        if (p.t_s > 35.0 && moving_again_s < 0.0 && tractor_speed_mps(s, p) > 5e-3) {
            moving_again_s = p.t_s;
        }
    }
    std::printf("[ figures ] outage at 30 s: link lost at %.2f s, at rest at %.2f s, moving again at %.2f s "
                "after the re-arm at 35 s\n",
                lost->t_s, at_rest_s, moving_again_s);
    ASSERT_GT(at_rest_s, 0.0) << "the vehicle did not come to rest";
    EXPECT_LT(at_rest_s, lost->t_s + s.realistic.estimator.stop_ramp_s + 0.5);
    for (const PeriodSample &p : r.samples) {
        if (p.t_s >= at_rest_s && p.t_s < 35.0) {
            EXPECT_LT(tractor_speed_mps(s, p), 1e-3) << "moved at " << p.t_s << " s before the re-arm";
        }
    }
    ASSERT_GT(moving_again_s, 35.0) << "the re-arm did not release the drives";
    EXPECT_LT(moving_again_s, 35.5);
    EXPECT_EQ(r.samples.back().target_faults, 0u);
}

TEST(CanLoop, CameraSilenceOverTheBusStopsAndOnlyALiveCameraReArms) {
    // The camera goes dark from 20 s to 30 s: the 5 s timeout passes at 25 s.
    // A re-arm at 27 s (still dark) is refused; one at 31.5 s (frames again) is taken.
    Scenario s = load_ea(40.0);
    s.realistic.sensors.camera.dropouts = {CameraDropout{20.0, 10.0}};
    s.realistic.can.operator_script.push_back(action(27.0, OperatorCommand::rearm));
    s.realistic.can.operator_script.push_back(action(31.5, OperatorCommand::rearm));
    const RunResult r = run_realistic(s);
    ASSERT_TRUE(r.completed);
    EXPECT_TRUE(r.realistic.camera_silent);
    EXPECT_NEAR(r.realistic.camera_silent_t_s, 25.0, 0.05);
    ASSERT_GE(r.realistic.stopped_t_s, 0.0);
    EXPECT_LT(r.realistic.stopped_t_s, 26.5);
    double moving_again_s = -1.0;
    for (const PeriodSample &p : r.samples) {
        if (p.t_s > r.realistic.stopped_t_s && p.t_s < 31.5) {
            EXPECT_LT(tractor_speed_mps(s, p), 1e-3) << "moved at " << p.t_s << " s";
        }
        if (p.t_s > 31.5 && moving_again_s < 0.0 && tractor_speed_mps(s, p) > 5e-3) {
            moving_again_s = p.t_s;
        }
    }
    const nsnt_can_operator_t *op = nsnt_hal_host_can_operator();
    std::printf("[ figures ] camera dark 20-30 s: silent at %.2f s, at rest at %.2f s, moving again at %.2f s; "
                "operator commands taken %u, refused %u\n",
                r.realistic.camera_silent_t_s, r.realistic.stopped_t_s, moving_again_s,
                static_cast<unsigned>(op->commands_taken), static_cast<unsigned>(op->commands_refused));
    EXPECT_EQ(op->commands_refused, 1u) << "the re-arm in the dark";
    EXPECT_EQ(op->commands_taken, 3u) << "arm, start, the re-arm with the camera back";
    ASSERT_GT(moving_again_s, 31.5);
    EXPECT_LT(moving_again_s, 32.0);
}

TEST(CanLoop, AStartAlignsTheReferenceToItsTime) {
    // The default run starts at 0 with t = 0 at 0. Here: start sent at 0.5 s
    // with t = 0 at 2.0 s (DSP clock): the drives wait, and from 2.0 s the
    // reference is the default run's, shifted by 2 s.
    Scenario base = load_ea(6.0);
    Scenario late = base;
    late.realistic.can.operator_script = {action(0.0, OperatorCommand::arm), action(0.5, OperatorCommand::start)};
    late.realistic.can.operator_script[1].start_at_s = 2.0;
    const RunResult a = run_realistic(base);
    const RunResult b = run_realistic(late);
    ASSERT_TRUE(a.completed && b.completed);
    const long shift = 200; // 2 s at 100 Hz
    for (std::size_t k = 0; k + shift < b.samples.size(); ++k) {
        const PeriodSample &p = b.samples[k + shift];
        EXPECT_EQ(p.ref.x_m, a.samples[k].ref.x_m) << "period " << k + shift;
        EXPECT_EQ(p.ref.y_m, a.samples[k].ref.y_m) << "period " << k + shift;
        EXPECT_EQ(p.ref.theta_rad, a.samples[k].ref.theta_rad) << "period " << k + shift;
    }
    for (long k = 0; k < shift; ++k) {
        const PeriodSample &p = b.samples[static_cast<std::size_t>(k)];
        EXPECT_LT(tractor_speed_mps(late, p), 1e-4) << "moved before the start's time, at " << p.t_s;
        EXPECT_EQ(p.drive_factor, 0.0) << p.t_s;
    }
    EXPECT_GT(tractor_speed_mps(late, b.samples[shift + 50]), 1e-3) << "not moving 0.5 s after the start's time";
}

TEST(CanLoop, AParameterWriteAtStandstillTunesTheController) {
    // Run A: k0 = 60 in the scenario. Run B: k0 = 90, and the operator writes
    // k0 = 60 at 0.5 s, before the start at 1.0 s. Both vehicles stand until
    // then, so from the start on B must be A, period for period. Run C: the
    // same write while the vehicle moves is refused and counted.
    Scenario a = load_ea(10.0);
    a.outer_loop.samson.k0_pm2 = 60.0;
    OperatorAction start = action(1.0, OperatorCommand::start);
    start.start_at_s = 1.0;
    a.realistic.can.operator_script = {action(0.0, OperatorCommand::arm), start};
    Scenario b = load_ea(10.0);
    OperatorAction write = action(0.5, OperatorCommand::parameter);
    write.parameter = "controller.outer_loop.k0";
    write.value = 60.0;
    b.realistic.can.operator_script = {action(0.0, OperatorCommand::arm), write, start};
    const RunResult ra = run_realistic(a);
    const RunResult rb = run_realistic(b);
    const std::uint32_t applied = nsnt_hal_host_can_operator()->parameters_applied;
    ASSERT_TRUE(ra.completed && rb.completed);
    EXPECT_EQ(applied, 1u);
    ASSERT_EQ(ra.samples.size(), rb.samples.size());
    // The commands the task computes while held differ until the write has
    // been applied (the period after it arrived); the vehicle stands anyway.
    for (std::size_t k = 0; k < 50; ++k) {
        EXPECT_EQ(ra.samples[k].e_pos_m, rb.samples[k].e_pos_m) << "period " << k;
    }
    EXPECT_NE(ra.samples[40].omega_0_radps, rb.samples[40].omega_0_radps) << "k0 differs before the write";
    for (std::size_t k = 52; k < ra.samples.size(); ++k) {
        EXPECT_EQ(ra.samples[k].e_pos_m, rb.samples[k].e_pos_m) << "period " << k;
        EXPECT_EQ(ra.samples[k].omega_0_radps, rb.samples[k].omega_0_radps) << "period " << k;
    }
    Scenario c = load_ea(10.0);
    write.at_s = 5.0;
    c.realistic.can.operator_script.push_back(write);
    const RunResult rc = run_realistic(c);
    ASSERT_TRUE(rc.completed);
    EXPECT_EQ(dsp_refused(rc, "not_standstill"), 1);
    EXPECT_EQ(nsnt_hal_host_can_operator()->parameters_applied, 0u);
}

} // namespace

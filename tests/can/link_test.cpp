// The DSP side of the CAN link (hal/can/link): camera pairing, operator
// commands and parameter writes with every refusal, the PC heartbeat across
// the clock wrap, and telemetry frames decoded back by the codec.
#include <gtest/gtest.h>

#include "pc_frame.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

extern "C" {
#include "nsnt/can/link.h"
#include "nsnt/fast_loop.h"
}

namespace {

// camera_pose at x, y [mm], heading [1e-4 rad].
nsnt_can_frame_t pose_frame(uint16_t counter, int64_t x_mm, int64_t y_mm, int64_t heading)
{
    return frame(NSNT_CAN_MSG_CAMERA_POSE, counter,
                 {{NSNT_CAN_SIG_CAMERA_POSE_X, x_mm},
                  {NSNT_CAN_SIG_CAMERA_POSE_Y, y_mm},
                  {NSNT_CAN_SIG_CAMERA_POSE_HEADING, heading}});
}

nsnt_can_frame_t time_frame(uint16_t counter, uint32_t capture_us)
{
    return frame(NSNT_CAN_MSG_CAMERA_POSE_TIME, counter, {{NSNT_CAN_SIG_CAMERA_POSE_TIME_CAPTURE_TIME_US, capture_us}});
}

nsnt_can_frame_t command_frame(uint16_t counter, uint16_t command, uint16_t trajectory = 0, uint32_t start_us = 0)
{
    return frame(NSNT_CAN_MSG_OPERATOR_COMMAND, counter,
                 {{NSNT_CAN_SIG_OPERATOR_COMMAND_COMMAND, command},
                  {NSNT_CAN_SIG_OPERATOR_COMMAND_TRAJECTORY_ID, trajectory},
                  {NSNT_CAN_SIG_OPERATOR_COMMAND_START_AT_US, start_us}});
}

// parameter_write of id := value (value in units of 1e-6).
nsnt_can_frame_t parameter_frame(uint16_t counter, uint16_t id, int64_t value_micro)
{
    return frame(NSNT_CAN_MSG_PARAMETER_WRITE, counter,
                 {{NSNT_CAN_SIG_PARAMETER_WRITE_PARAMETER_ID, id}, {NSNT_CAN_SIG_PARAMETER_WRITE_VALUE, value_micro}});
}

class Link : public ::testing::Test {
protected:
    void SetUp() override { nsnt_can_link_init(&link, 500000u); }

    nsnt_can_error_t rx(const nsnt_can_frame_t &f, uint32_t now_us, int16_t standstill = 1)
    {
        return nsnt_can_link_receive(&link, &f, now_us, standstill).error;
    }

    uint16_t refused(nsnt_can_link_refusal_t r) const { return link.refused[r]; }

    uint32_t total_refused() const
    {
        uint32_t n = 0;
        for (uint16_t r : link.refused) {
            n += r;
        }
        return n;
    }

    nsnt_can_link_t link{};
};

TEST_F(Link, CameraPoseThenTimeIsPaired)
{
    EXPECT_EQ(rx(pose_frame(3, 1234, -567, 15000), 1000u), NSNT_CAN_OK);
    nsnt_pose_t z{};
    uint32_t capture_us = 0;
    EXPECT_EQ(nsnt_can_link_pop_camera_pose(&link, &z, &capture_us), NSNT_ERR_NO_DATA) << "half a pair is no sample";
    EXPECT_EQ(rx(time_frame(3, 987654u), 1200u), NSNT_CAN_OK);
    ASSERT_EQ(nsnt_can_link_pop_camera_pose(&link, &z, &capture_us), NSNT_OK);
    EXPECT_NEAR(z.x_m, 1.234f, 1e-6f);
    EXPECT_NEAR(z.y_m, -0.567f, 1e-6f);
    EXPECT_NEAR(z.theta_rad, 1.5f, 1e-6f);
    EXPECT_EQ(capture_us, 987654u);
    EXPECT_EQ(nsnt_can_link_pop_camera_pose(&link, &z, &capture_us), NSNT_ERR_NO_DATA);
    EXPECT_EQ(total_refused(), 0u);
}

TEST_F(Link, CameraTimeThenPoseIsPaired)
{
    EXPECT_EQ(rx(time_frame(9, 42u), 1000u), NSNT_CAN_OK);
    EXPECT_EQ(rx(pose_frame(9, -2000, 3000, -31416), 1100u), NSNT_CAN_OK);
    nsnt_pose_t z{};
    uint32_t capture_us = 0;
    ASSERT_EQ(nsnt_can_link_pop_camera_pose(&link, &z, &capture_us), NSNT_OK);
    EXPECT_NEAR(z.x_m, -2.0f, 1e-6f);
    EXPECT_NEAR(z.y_m, 3.0f, 1e-6f);
    EXPECT_NEAR(z.theta_rad, -3.1416f, 1e-6f);
    EXPECT_EQ(capture_us, 42u);
    EXPECT_EQ(total_refused(), 0u);
}

TEST_F(Link, CameraPosesComeOutOldestFirst)
{
    for (uint16_t k = 0; k < 3; ++k) {
        rx(pose_frame(k, 100 * k, 0, 0), 1000u * k);
        rx(time_frame(k, 5000u + k), 1000u * k + 10u);
    }
    for (uint16_t k = 0; k < 3; ++k) {
        nsnt_pose_t z{};
        uint32_t capture_us = 0;
        ASSERT_EQ(nsnt_can_link_pop_camera_pose(&link, &z, &capture_us), NSNT_OK);
        EXPECT_EQ(capture_us, 5000u + k);
        EXPECT_NEAR(z.x_m, 0.1f * k, 1e-6f);
    }
}

TEST_F(Link, CameraPoseWithoutItsTimeIsDroppedAndCounted)
{
    rx(pose_frame(1, 10, 20, 30), 1000u);
    // Its time never comes: the window passes.
    nsnt_can_link_tick(&link, 1000u + NSNT_CAN_LINK_PAIR_WINDOW_US + 1u);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_CAMERA_UNPAIRED), 1u);
    // A time with that counter arriving late pairs with nothing.
    rx(time_frame(1, 77u), 1000u + NSNT_CAN_LINK_PAIR_WINDOW_US + 2u);
    nsnt_pose_t z{};
    uint32_t capture_us = 0;
    EXPECT_EQ(nsnt_can_link_pop_camera_pose(&link, &z, &capture_us), NSNT_ERR_NO_DATA);
}

TEST_F(Link, CameraHalfOvertakenByTheNextPairIsCounted)
{
    rx(pose_frame(1, 10, 20, 30), 1000u); // its time frame is lost
    rx(pose_frame(2, 11, 21, 31), 2000u);
    rx(time_frame(2, 99u), 2100u);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_CAMERA_UNPAIRED), 1u);
    nsnt_pose_t z{};
    uint32_t capture_us = 0;
    ASSERT_EQ(nsnt_can_link_pop_camera_pose(&link, &z, &capture_us), NSNT_OK);
    EXPECT_EQ(capture_us, 99u);
    EXPECT_NEAR(z.x_m, 0.011f, 1e-6f);
}

TEST_F(Link, ReplayedCameraFrameIsRefusedAndCounted)
{
    const nsnt_can_frame_t p = pose_frame(4, 1, 2, 3);
    EXPECT_EQ(rx(p, 1000u), NSNT_CAN_OK);
    EXPECT_EQ(rx(p, 1100u), NSNT_CAN_ERR_COUNTER_REPEAT);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_COUNTER_REPEAT), 1u);
    EXPECT_EQ(rx(pose_frame(12, 1, 2, 3), 1200u), NSNT_CAN_ERR_COUNTER_STALE);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_COUNTER_STALE), 1u);
}

TEST_F(Link, CorruptCameraFrameIsRefusedAndCounted)
{
    nsnt_can_frame_t p = pose_frame(4, 1, 2, 3);
    p.data[3] ^= 0x10u;
    EXPECT_EQ(rx(p, 1000u), NSNT_CAN_ERR_CRC);
    rx(time_frame(4, 5u), 1100u);
    nsnt_pose_t z{};
    uint32_t capture_us = 0;
    EXPECT_EQ(nsnt_can_link_pop_camera_pose(&link, &z, &capture_us), NSNT_ERR_NO_DATA);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_CRC), 1u);
}

TEST_F(Link, CameraPoseOutOfRangeIsRefused)
{
    // x raw -32768 is below the DBC's minimum (-32.767 m): build it by hand.
    nsnt_can_frame_t p = pose_frame(5, 0, 0, 0);
    p.data[2] = 0x00u;
    p.data[3] = 0x80u;
    p.data[0] = nsnt_can_frame_crc(p.id, p.data);
    EXPECT_EQ(rx(p, 1000u), NSNT_CAN_ERR_RANGE);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_RANGE), 1u);
    rx(time_frame(5, 5u), 1100u);
    nsnt_pose_t z{};
    uint32_t capture_us = 0;
    EXPECT_EQ(nsnt_can_link_pop_camera_pose(&link, &z, &capture_us), NSNT_ERR_NO_DATA);
}

TEST_F(Link, BadDlcAndUnknownIdAndDspFramesAreCounted)
{
    nsnt_can_frame_t p = pose_frame(1, 0, 0, 0);
    p.dlc = 7;
    EXPECT_EQ(rx(p, 1000u), NSNT_CAN_ERR_DLC);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_DLC), 1u);
    p = pose_frame(1, 0, 0, 0);
    p.id = 0x7F0u;
    EXPECT_EQ(rx(p, 1000u), NSNT_CAN_ERR_UNKNOWN_ID);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_FORMAT), 1u);
    nsnt_can_frame_t hb{};
    nsnt_can_link_t other{};
    nsnt_can_link_init(&other, 0u);
    ASSERT_EQ(nsnt_can_link_build_heartbeat(&other, NSNT_CAN_STATE_ARMED, 1u, &hb).error, NSNT_CAN_OK);
    EXPECT_NE(rx(hb, 1000u), NSNT_CAN_OK);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_NOT_FOR_DSP), 1u);
}

TEST_F(Link, OperatorCommandsAreQueuedInOrder)
{
    rx(command_frame(0, NSNT_CAN_COMMAND_ARM), 1u);
    rx(command_frame(1, NSNT_CAN_COMMAND_START, 7, 123456789u), 2u);
    rx(command_frame(2, NSNT_CAN_COMMAND_STOP), 3u);
    rx(command_frame(3, NSNT_CAN_COMMAND_REARM), 4u);
    nsnt_can_link_command_t c{};
    ASSERT_EQ(nsnt_can_link_pop_command(&link, &c), NSNT_OK);
    EXPECT_EQ(c.kind, NSNT_CAN_LINK_CMD_ARM);
    ASSERT_EQ(nsnt_can_link_pop_command(&link, &c), NSNT_OK);
    EXPECT_EQ(c.kind, NSNT_CAN_LINK_CMD_START);
    EXPECT_EQ(c.trajectory_id, 7u);
    EXPECT_EQ(c.start_at_us, 123456789u);
    ASSERT_EQ(nsnt_can_link_pop_command(&link, &c), NSNT_OK);
    EXPECT_EQ(c.kind, NSNT_CAN_LINK_CMD_STOP);
    ASSERT_EQ(nsnt_can_link_pop_command(&link, &c), NSNT_OK);
    EXPECT_EQ(c.kind, NSNT_CAN_LINK_CMD_REARM);
    EXPECT_EQ(nsnt_can_link_pop_command(&link, &c), NSNT_ERR_NO_DATA);
    EXPECT_EQ(total_refused(), 0u);
}

TEST_F(Link, EmergencyStopReachesAFullQueue)
{
    for (uint16_t k = 0; k < NSNT_CAN_LINK_COMMAND_QUEUE; ++k) {
        rx(command_frame(k, NSNT_CAN_COMMAND_ARM), k);
    }
    rx(command_frame(NSNT_CAN_LINK_COMMAND_QUEUE, NSNT_CAN_COMMAND_STOP), 10u);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_QUEUE_FULL), 1u);
    rx(command_frame(NSNT_CAN_LINK_COMMAND_QUEUE + 1, NSNT_CAN_COMMAND_EMERGENCY_STOP), 11u);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_QUEUE_FULL), 2u);
    nsnt_can_link_command_t c{};
    nsnt_can_link_command_kind_t last = NSNT_CAN_LINK_CMD_ARM;
    uint16_t n = 0;
    while (nsnt_can_link_pop_command(&link, &c) == NSNT_OK) {
        last = c.kind;
        ++n;
    }
    EXPECT_EQ(n, NSNT_CAN_LINK_COMMAND_QUEUE);
    EXPECT_EQ(last, NSNT_CAN_LINK_CMD_EMERGENCY_STOP);
}

TEST_F(Link, ReplayedCommandIsRefused)
{
    const nsnt_can_frame_t f = command_frame(5, NSNT_CAN_COMMAND_START, 1, 1000u);
    EXPECT_EQ(rx(f, 1u), NSNT_CAN_OK);
    EXPECT_EQ(rx(f, 2u), NSNT_CAN_ERR_COUNTER_REPEAT);
    EXPECT_EQ(rx(command_frame(1, NSNT_CAN_COMMAND_START, 1, 1000u), 3u), NSNT_CAN_ERR_COUNTER_STALE);
    nsnt_can_link_command_t c{};
    EXPECT_EQ(nsnt_can_link_pop_command(&link, &c), NSNT_OK);
    EXPECT_EQ(nsnt_can_link_pop_command(&link, &c), NSNT_ERR_NO_DATA) << "only the first START is taken";
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_COUNTER_REPEAT), 1u);
    EXPECT_EQ(refused(NSNT_CAN_LINK_REFUSED_COUNTER_STALE), 1u);
}

TEST_F(Link, ParameterWriteAccepted)
{
    const nsnt_can_link_parameter_t *xi = nullptr;
    for (const auto &p : nsnt_can_link_parameters) {
        if (std::string(p.name) == "controller.outer_loop.xi") {
            xi = &p;
        }
    }
    ASSERT_NE(xi, nullptr);
    EXPECT_EQ(rx(parameter_frame(0, xi->id, 1500000), 1u, 1), NSNT_CAN_OK);
    nsnt_can_link_command_t c{};
    ASSERT_EQ(nsnt_can_link_pop_command(&link, &c), NSNT_OK);
    EXPECT_EQ(c.kind, NSNT_CAN_LINK_CMD_PARAMETER);
    EXPECT_EQ(c.parameter_id, xi->id);
    EXPECT_NEAR(c.value, 1.5f, 1e-6f);
    EXPECT_EQ(total_refused(), 0u);
}

TEST_F(Link, ParameterTableIsConsistent)
{
    for (uint16_t i = 0; i < NSNT_CAN_LINK_PARAMETER_COUNT; ++i) {
        const nsnt_can_link_parameter_t &p = nsnt_can_link_parameters[i];
        EXPECT_LT(p.min_micro, p.max_micro) << p.name;
        EXPECT_EQ(nsnt_can_link_parameter(p.id), &p) << p.name << ": ids must be unique";
    }
    EXPECT_EQ(nsnt_can_link_parameter(0u), nullptr);
}

// Each refusal of a parameter write: counted by its reason, nothing queued.
TEST_F(Link, ParameterWriteRefusals)
{
    const nsnt_can_link_parameter_t &k0 = nsnt_can_link_parameters[0];
    const int64_t above = int64_t{k0.max_micro} + 1; // one step of the frame's 1e-6 beyond
    const int64_t below = int64_t{k0.min_micro} - 1;
    const int64_t inside = (int64_t{k0.min_micro} + k0.max_micro) / 2;
    struct Case {
        const char *what;
        nsnt_can_frame_t f;
        int16_t standstill;
        nsnt_can_error_t error;
        nsnt_can_link_refusal_t reason;
    };
    nsnt_can_frame_t corrupt = parameter_frame(6, k0.id, inside);
    corrupt.data[5] ^= 0x01u;
    nsnt_can_frame_t short_frame = parameter_frame(6, k0.id, inside);
    short_frame.dlc = 4;
    const Case cases[] = {
        {"unknown id", parameter_frame(1, 999, inside), 1, NSNT_CAN_OK, NSNT_CAN_LINK_REFUSED_UNKNOWN_PARAMETER},
        {"above max", parameter_frame(2, k0.id, above), 1, NSNT_CAN_OK, NSNT_CAN_LINK_REFUSED_PARAMETER_BOUNDS},
        {"below min", parameter_frame(3, k0.id, below), 1, NSNT_CAN_OK, NSNT_CAN_LINK_REFUSED_PARAMETER_BOUNDS},
        {"moving", parameter_frame(4, k0.id, inside), 0, NSNT_CAN_OK, NSNT_CAN_LINK_REFUSED_NOT_STANDSTILL},
        {"replayed", parameter_frame(4, k0.id, inside), 1, NSNT_CAN_ERR_COUNTER_REPEAT,
         NSNT_CAN_LINK_REFUSED_COUNTER_REPEAT},
        {"stale", parameter_frame(12, k0.id, inside), 1, NSNT_CAN_ERR_COUNTER_STALE,
         NSNT_CAN_LINK_REFUSED_COUNTER_STALE},
        {"bad CRC", corrupt, 1, NSNT_CAN_ERR_CRC, NSNT_CAN_LINK_REFUSED_CRC},
        {"bad DLC", short_frame, 1, NSNT_CAN_ERR_DLC, NSNT_CAN_LINK_REFUSED_DLC},
    };
    uint32_t before = 0;
    for (const Case &c : cases) {
        const uint16_t reason_before = refused(c.reason);
        EXPECT_EQ(rx(c.f, 1u, c.standstill), c.error) << c.what;
        EXPECT_EQ(refused(c.reason), reason_before + 1u) << c.what;
        EXPECT_EQ(total_refused(), before + 1u) << c.what << ": counted once, under its reason only";
        before = total_refused();
        nsnt_can_link_command_t cmd{};
        EXPECT_EQ(nsnt_can_link_pop_command(&link, &cmd), NSNT_ERR_NO_DATA) << c.what;
    }
    // The same write at standstill, with a fresh counter, is taken.
    EXPECT_EQ(rx(parameter_frame(7, k0.id, inside), 1u, 1), NSNT_CAN_OK);
    nsnt_can_link_command_t cmd{};
    EXPECT_EQ(nsnt_can_link_pop_command(&link, &cmd), NSNT_OK);
}

TEST_F(Link, HeartbeatTimeoutAcrossTheClockWrap)
{
    const uint32_t t0 = 0xFFFFFFFFu - 100000u; // 0.1 s before the 32-bit µs clock wraps
    EXPECT_EQ(nsnt_can_link_tick(&link, t0), NSNT_CAN_LINK_PC_NONE);
    EXPECT_EQ(rx(frame(NSNT_CAN_MSG_HEARTBEAT_PC, 0, {}), t0), NSNT_CAN_OK);
    EXPECT_EQ(nsnt_can_link_tick(&link, t0 + 200000u), NSNT_CAN_LINK_PC_ALIVE) << "wrapped, 0.2 s after";
    EXPECT_EQ(nsnt_can_link_tick(&link, t0 + 500000u), NSNT_CAN_LINK_PC_ALIVE) << "at the timeout";
    EXPECT_EQ(nsnt_can_link_tick(&link, t0 + 500001u), NSNT_CAN_LINK_PC_LOST) << "past the timeout";
    EXPECT_EQ(rx(frame(NSNT_CAN_MSG_HEARTBEAT_PC, 1, {}), t0 + 600000u), NSNT_CAN_OK);
    EXPECT_EQ(nsnt_can_link_tick(&link, t0 + 700000u), NSNT_CAN_LINK_PC_ALIVE) << "a new heartbeat revives it";
    // A replayed heartbeat does not keep the link alive.
    EXPECT_EQ(rx(frame(NSNT_CAN_MSG_HEARTBEAT_PC, 1, {}), t0 + 1000000u), NSNT_CAN_ERR_COUNTER_REPEAT);
    EXPECT_EQ(nsnt_can_link_tick(&link, t0 + 1100001u), NSNT_CAN_LINK_PC_LOST);
}

TEST_F(Link, HeartbeatDspCarriesStateAndClock)
{
    nsnt_can_frame_t f{};
    nsnt_can_values_t v{};
    for (uint16_t k = 0; k < 2; ++k) {
        ASSERT_EQ(nsnt_can_link_build_heartbeat(&link, NSNT_CAN_STATE_RUNNING, 4000000000u + k, &f).error, NSNT_CAN_OK);
        ASSERT_EQ(nsnt_can_decode(&f, nullptr, &v).error, NSNT_CAN_OK);
        EXPECT_EQ(v.message, NSNT_CAN_MSG_HEARTBEAT_DSP);
        EXPECT_EQ(v.raw[NSNT_CAN_SIG_COUNTER], k);
        EXPECT_EQ(v.raw[NSNT_CAN_SIG_HEARTBEAT_DSP_STATE], NSNT_CAN_STATE_RUNNING);
        EXPECT_EQ(v.raw[NSNT_CAN_SIG_HEARTBEAT_DSP_DSP_TIME_US], 4000000000 + k);
    }
}

nsnt_telemetry_t sample_telemetry(uint16_t n)
{
    nsnt_telemetry_t t{};
    t.n_trailers = n;
    for (uint16_t i = 0; i < n; ++i) {
        t.beta_rad[i] = 0.1f * static_cast<float>(i + 1) - 0.25f;
    }
    t.q_N.theta_rad = 2.0f * 3.14159265f + 0.5f; // one turn up: sent wrapped
    t.q_N.x_m = 1.25f;
    t.q_N.y_m = -0.75f;
    t.ref.pose.theta_rad = -0.3f;
    t.ref.pose.x_m = 1.3f;
    t.ref.pose.y_m = -0.7f;
    t.e_N.theta_rad = 0.02f;
    t.e_N.x_m = 0.001f;
    t.e_N.y_m = -0.002f;
    t.u0_cmd.omega_radps = 0.2f;
    t.u0_cmd.v_mps = -0.15f;
    t.scale = 1.5f;
    t.wheel_right_radps = 3.0f;
    t.wheel_left_radps = -2.5f;
    t.stop_factor = 1.0f;
    t.faults = NSNT_FAULT_CAMERA_SILENT;
    t.jackknife_joints = 1;
    t.status = NSNT_ERR_CAMERA_SILENT;
    return t;
}

float phys_of(const nsnt_can_values_t &v, uint16_t i)
{
    return nsnt_can_to_phys(&nsnt_can_messages[v.message].signals[i], v.raw[i]);
}

TEST_F(Link, TelemetryForThreeTrailersRoundTrips)
{
    // Some refusals to report.
    nsnt_can_frame_t bad = pose_frame(1, 0, 0, 0);
    bad.data[4] ^= 1u;
    rx(bad, 1u);
    rx(parameter_frame(0, 999, 0), 2u);
    rx(parameter_frame(1, nsnt_can_link_parameters[0].id, 1000000), 3u, 0);

    const nsnt_telemetry_t t = sample_telemetry(3);
    nsnt_can_link_timing_t timing{};
    timing.target_faults = NSNT_TARGET_FAULT_TASK_MISSED;
    timing.task_exec_us = 812u;
    timing.fast_exec_max_us = 95u;
    timing.deadline_misses = 2u;
    nsnt_can_frame_t out[NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES];
    uint16_t n = 0;
    ASSERT_EQ(nsnt_can_link_build_telemetry(&link, &t, &timing, out, NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES, &n).error,
              NSNT_CAN_OK);
    ASSERT_EQ(n, 9u) << "8 frames and one joint group for N = 3";

    nsnt_can_values_t v[9];
    for (uint16_t i = 0; i < n; ++i) {
        ASSERT_EQ(nsnt_can_decode(&out[i], nullptr, &v[i]).error, NSNT_CAN_OK) << "frame " << i;
    }
    EXPECT_EQ(v[0].message, NSNT_CAN_MSG_TELEMETRY_STATUS);
    EXPECT_EQ(v[0].raw[NSNT_CAN_SIG_TELEMETRY_STATUS_FAULTS], NSNT_FAULT_CAMERA_SILENT);
    EXPECT_EQ(v[0].raw[NSNT_CAN_SIG_TELEMETRY_STATUS_TARGET_FAULTS], NSNT_TARGET_FAULT_TASK_MISSED);
    EXPECT_EQ(v[0].raw[NSNT_CAN_SIG_TELEMETRY_STATUS_STATUS], NSNT_ERR_CAMERA_SILENT);
    EXPECT_EQ(v[0].raw[NSNT_CAN_SIG_TELEMETRY_STATUS_JACKKNIFE_JOINTS], 1);

    EXPECT_EQ(v[1].message, NSNT_CAN_MSG_TELEMETRY_ESTIMATE);
    EXPECT_NEAR(phys_of(v[1], NSNT_CAN_SIG_TELEMETRY_ESTIMATE_X), 1.25f, 0.0006f);
    EXPECT_NEAR(phys_of(v[1], NSNT_CAN_SIG_TELEMETRY_ESTIMATE_Y), -0.75f, 0.0006f);
    EXPECT_NEAR(phys_of(v[1], NSNT_CAN_SIG_TELEMETRY_ESTIMATE_HEADING), 0.5f, 0.0001f) << "wrapped to [-pi, pi]";

    EXPECT_EQ(v[2].message, NSNT_CAN_MSG_TELEMETRY_REFERENCE);
    EXPECT_NEAR(phys_of(v[2], NSNT_CAN_SIG_TELEMETRY_REFERENCE_HEADING), -0.3f, 0.0001f);
    EXPECT_NEAR(phys_of(v[2], NSNT_CAN_SIG_TELEMETRY_REFERENCE_X), 1.3f, 0.0006f);

    EXPECT_EQ(v[3].message, NSNT_CAN_MSG_TELEMETRY_ERROR);
    EXPECT_NEAR(phys_of(v[3], NSNT_CAN_SIG_TELEMETRY_ERROR_E_X), 0.001f, 6e-6f);
    EXPECT_NEAR(phys_of(v[3], NSNT_CAN_SIG_TELEMETRY_ERROR_E_Y), -0.002f, 6e-6f);
    EXPECT_NEAR(phys_of(v[3], NSNT_CAN_SIG_TELEMETRY_ERROR_E_HEADING), 0.02f, 0.0001f);

    EXPECT_EQ(v[4].message, NSNT_CAN_MSG_TELEMETRY_COMMAND);
    EXPECT_NEAR(phys_of(v[4], NSNT_CAN_SIG_TELEMETRY_COMMAND_U0_V), -0.15f, 0.0001f);
    EXPECT_NEAR(phys_of(v[4], NSNT_CAN_SIG_TELEMETRY_COMMAND_U0_OMEGA), 0.2f, 0.0001f);
    EXPECT_NEAR(phys_of(v[4], NSNT_CAN_SIG_TELEMETRY_COMMAND_SCALE), 1.5f, 0.001f);

    EXPECT_EQ(v[5].message, NSNT_CAN_MSG_TELEMETRY_WHEELS);
    EXPECT_NEAR(phys_of(v[5], NSNT_CAN_SIG_TELEMETRY_WHEELS_WHEEL_RIGHT), 3.0f, 0.001f);
    EXPECT_NEAR(phys_of(v[5], NSNT_CAN_SIG_TELEMETRY_WHEELS_WHEEL_LEFT), -2.5f, 0.001f);
    EXPECT_NEAR(phys_of(v[5], NSNT_CAN_SIG_TELEMETRY_WHEELS_STOP_FACTOR), 1.0f, 0.004f);

    EXPECT_EQ(v[6].message, NSNT_CAN_MSG_TELEMETRY_TIMING);
    EXPECT_EQ(v[6].raw[NSNT_CAN_SIG_TELEMETRY_TIMING_TASK_EXEC_US], 812);
    EXPECT_EQ(v[6].raw[NSNT_CAN_SIG_TELEMETRY_TIMING_FAST_EXEC_MAX_US], 95);
    EXPECT_EQ(v[6].raw[NSNT_CAN_SIG_TELEMETRY_TIMING_DEADLINE_MISSES], 2);

    EXPECT_EQ(v[7].message, NSNT_CAN_MSG_TELEMETRY_REJECTS);
    EXPECT_EQ(v[7].raw[NSNT_CAN_SIG_TELEMETRY_REJECTS_REJECTED_CRC], 1);
    EXPECT_EQ(v[7].raw[NSNT_CAN_SIG_TELEMETRY_REJECTS_REJECTED_COUNTER], 0);
    EXPECT_EQ(v[7].raw[NSNT_CAN_SIG_TELEMETRY_REJECTS_REJECTED_RANGE], 1) << "the unknown parameter";
    EXPECT_EQ(v[7].raw[NSNT_CAN_SIG_TELEMETRY_REJECTS_REJECTED_FORMAT], 1) << "the write while moving";

    EXPECT_EQ(v[8].message, NSNT_CAN_MSG_TELEMETRY_JOINTS);
    EXPECT_EQ(v[8].raw[NSNT_CAN_SIG_TELEMETRY_JOINTS_GROUP], 0);
    EXPECT_NEAR(phys_of(v[8], NSNT_CAN_SIG_TELEMETRY_JOINTS_BETA_1), t.beta_rad[0], 0.0001f);
    EXPECT_NEAR(phys_of(v[8], NSNT_CAN_SIG_TELEMETRY_JOINTS_BETA_2), t.beta_rad[1], 0.0001f);
    EXPECT_NEAR(phys_of(v[8], NSNT_CAN_SIG_TELEMETRY_JOINTS_BETA_3), t.beta_rad[2], 0.0001f);

    // The next period's frames carry the next counter.
    ASSERT_EQ(nsnt_can_link_build_telemetry(&link, &t, &timing, out, NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES, &n).error,
              NSNT_CAN_OK);
    nsnt_can_values_t next{};
    ASSERT_EQ(nsnt_can_decode(&out[0], nullptr, &next).error, NSNT_CAN_OK);
    EXPECT_EQ(next.raw[NSNT_CAN_SIG_COUNTER], 1);
}

TEST_F(Link, TelemetryJointGroupsForSevenTrailers)
{
    const nsnt_telemetry_t t = sample_telemetry(7);
    const nsnt_can_link_timing_t timing{};
    nsnt_can_frame_t out[NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES];
    uint16_t n = 0;
    ASSERT_EQ(nsnt_can_link_build_telemetry(&link, &t, &timing, out, NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES, &n).error,
              NSNT_CAN_OK);
    ASSERT_EQ(n, 11u) << "ceil(7/3) = 3 joint groups";
    const uint16_t beta7 = NSNT_CAN_SIG_TELEMETRY_JOINTS_BETA_7;
    const uint16_t beta8 = NSNT_CAN_SIG_TELEMETRY_JOINTS_BETA_8;
    nsnt_can_values_t v{};
    ASSERT_EQ(nsnt_can_decode(&out[10], nullptr, &v).error, NSNT_CAN_OK);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_JOINTS_GROUP], 2);
    EXPECT_NEAR(phys_of(v, beta7), t.beta_rad[6], 0.0001f);
    EXPECT_EQ(v.raw[beta8], 0) << "a joint beyond N is sent as 0";
    // Capacity short of the frames: nothing written, an error.
    EXPECT_EQ(nsnt_can_link_build_telemetry(&link, &t, &timing, out, 10u, &n).error, NSNT_CAN_ERR_DLC);
    EXPECT_EQ(n, 0u);
}

TEST_F(Link, TelemetrySaturatesAndSendsNonFiniteAsALimit)
{
    nsnt_telemetry_t t = sample_telemetry(3);
    t.e_N.x_m = 5.0f;                                         // beyond +0.32767 m
    t.e_N.y_m = -5.0f;                                        // beyond -0.32767 m
    t.u0_cmd.v_mps = std::numeric_limits<float>::quiet_NaN(); // NaN: the minimum
    t.u0_cmd.omega_radps = std::numeric_limits<float>::infinity();
    t.scale = 0.5f; // below its minimum 1
    t.beta_rad[1] = -std::numeric_limits<float>::infinity();
    t.jackknife_joints = 300; // beyond the 8-bit field
    nsnt_can_link_timing_t timing{};
    timing.task_exec_us = 70000u;     // beyond the 16-bit field
    timing.deadline_misses = 100000u; // beyond the 16-bit field
    nsnt_can_frame_t out[NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES];
    uint16_t n = 0;
    ASSERT_EQ(nsnt_can_link_build_telemetry(&link, &t, &timing, out, NSNT_CAN_LINK_TELEMETRY_MAX_FRAMES, &n).error,
              NSNT_CAN_OK);
    ASSERT_EQ(n, 9u);
    nsnt_can_values_t v[9];
    for (uint16_t i = 0; i < n; ++i) {
        ASSERT_EQ(nsnt_can_decode(&out[i], nullptr, &v[i]).error, NSNT_CAN_OK) << "frame " << i;
    }
    const nsnt_can_signal_t *err = nsnt_can_messages[NSNT_CAN_MSG_TELEMETRY_ERROR].signals;
    const nsnt_can_signal_t *cmd = nsnt_can_messages[NSNT_CAN_MSG_TELEMETRY_COMMAND].signals;
    const nsnt_can_signal_t *joints = nsnt_can_messages[NSNT_CAN_MSG_TELEMETRY_JOINTS].signals;
    EXPECT_EQ(v[3].raw[NSNT_CAN_SIG_TELEMETRY_ERROR_E_X], err[NSNT_CAN_SIG_TELEMETRY_ERROR_E_X].raw_max);
    EXPECT_EQ(v[3].raw[NSNT_CAN_SIG_TELEMETRY_ERROR_E_Y], err[NSNT_CAN_SIG_TELEMETRY_ERROR_E_Y].raw_min);
    EXPECT_EQ(v[4].raw[NSNT_CAN_SIG_TELEMETRY_COMMAND_U0_V], cmd[NSNT_CAN_SIG_TELEMETRY_COMMAND_U0_V].raw_min);
    EXPECT_EQ(v[4].raw[NSNT_CAN_SIG_TELEMETRY_COMMAND_U0_OMEGA], cmd[NSNT_CAN_SIG_TELEMETRY_COMMAND_U0_OMEGA].raw_max);
    EXPECT_EQ(v[4].raw[NSNT_CAN_SIG_TELEMETRY_COMMAND_SCALE], cmd[NSNT_CAN_SIG_TELEMETRY_COMMAND_SCALE].raw_min);
    EXPECT_EQ(v[8].raw[NSNT_CAN_SIG_TELEMETRY_JOINTS_BETA_2], joints[NSNT_CAN_SIG_TELEMETRY_JOINTS_BETA_2].raw_min);
    EXPECT_EQ(v[0].raw[NSNT_CAN_SIG_TELEMETRY_STATUS_JACKKNIFE_JOINTS], 255);
    EXPECT_EQ(v[6].raw[NSNT_CAN_SIG_TELEMETRY_TIMING_TASK_EXEC_US], 65535);
    EXPECT_EQ(v[6].raw[NSNT_CAN_SIG_TELEMETRY_TIMING_DEADLINE_MISSES], 65535);
}

TEST_F(Link, BoardFrameSaturatesCameraCounts)
{
    nsnt_telemetry_t t = sample_telemetry(1);
    t.camera_accepted = 70000u;
    t.camera_rejected = 12u;
    nsnt_can_frame_t f{};
    ASSERT_EQ(nsnt_can_link_build_board(&link, &t, 345u, &f).error, NSNT_CAN_OK);
    nsnt_can_values_t v{};
    ASSERT_EQ(nsnt_can_decode(&f, nullptr, &v).error, NSNT_CAN_OK);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_BOARD_STACK_USED_MAX_WORDS], 345);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_BOARD_CAMERA_ACCEPTED], 65535);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_BOARD_CAMERA_REJECTED], 12);
}

TEST(LinkApi, NullArgumentsAreRefused)
{
    nsnt_can_link_t link{};
    nsnt_can_link_init(&link, 0u);
    EXPECT_EQ(link.heartbeat_timeout_us, NSNT_CAN_LINK_HEARTBEAT_TIMEOUT_US);
    nsnt_pose_t z{};
    uint32_t t = 0;
    nsnt_can_link_command_t c{};
    EXPECT_EQ(nsnt_can_link_receive(&link, nullptr, 0u, 1).error, NSNT_CAN_ERR_NULL);
    EXPECT_EQ(nsnt_can_link_pop_camera_pose(&link, nullptr, &t), NSNT_ERR_NULL);
    EXPECT_EQ(nsnt_can_link_pop_camera_pose(nullptr, &z, &t), NSNT_ERR_NULL);
    EXPECT_EQ(nsnt_can_link_pop_command(&link, nullptr), NSNT_ERR_NULL);
    EXPECT_EQ(nsnt_can_link_pop_command(nullptr, &c), NSNT_ERR_NULL);
    for (int r = 0; r < NSNT_CAN_LINK_REFUSAL_COUNT; ++r) {
        EXPECT_STRNE(nsnt_can_link_refusal_str(static_cast<nsnt_can_link_refusal_t>(r)), "unknown refusal reason");
    }
}

} // namespace

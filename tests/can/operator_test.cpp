// operator_test.cpp - the operator state machine (hal/can/link,
// nsnt/can/operator.h) on its own: the link fed with codec frames, a control
// task behind the host HAL, the backend's view handed in by hand. Arm and
// start with the hold released at the period the task reaches start_at_us,
// refused and cancelled starts, the stops and re-arm as outputs, the PC
// heartbeat lost only while moving, parameter writes applied or refused and
// counted, and the heartbeat_dsp state.
#include <gtest/gtest.h>

#include "pc_frame.hpp"

#include <cmath>

extern "C" {
#include "nsnt/can/operator.h"
#include "nsnt/fast_loop.h"
#include "nsnt/hal_host.h"
#include "nsnt_ea_scenario.h"
}

namespace {

const float kBeta[3] = {0.05f, -0.02f, 0.01f};

class Operator : public ::testing::Test {
protected:
    void SetUp() override
    {
        nsnt_hal_host_reset();
        nsnt_can_link_init(&link_, 300000u);
        nsnt_can_operator_init(&op_, 1);
        ASSERT_EQ(nsnt_control_task_init(&task_, &nsnt_ea_controller).status, NSNT_OK);
        in_.now_us = 0u;
        in_.standstill = 1;
    }

    // The PC sends operator_command; the link takes it at in_.now_us.
    void command(uint16_t cmd, uint32_t start_at_us = 0u, uint16_t trajectory = 0u)
    {
        const nsnt_can_frame_t f = frame(NSNT_CAN_MSG_OPERATOR_COMMAND, ++counter_,
                                         {{NSNT_CAN_SIG_OPERATOR_COMMAND_COMMAND, cmd},
                                          {NSNT_CAN_SIG_OPERATOR_COMMAND_TRAJECTORY_ID, trajectory},
                                          {NSNT_CAN_SIG_OPERATOR_COMMAND_START_AT_US, start_at_us}});
        ASSERT_EQ(nsnt_can_link_receive(&link_, &f, in_.now_us, in_.standstill).error, NSNT_CAN_OK);
    }

    void parameter_write(uint16_t id, int64_t value_micro)
    {
        const nsnt_can_frame_t f =
            frame(NSNT_CAN_MSG_PARAMETER_WRITE, ++counter_,
                  {{NSNT_CAN_SIG_PARAMETER_WRITE_PARAMETER_ID, id}, {NSNT_CAN_SIG_PARAMETER_WRITE_VALUE, value_micro}});
        (void)nsnt_can_link_receive(&link_, &f, in_.now_us, 1);
    }

    // Takes the one waiting command; returns the outputs.
    nsnt_can_operator_out_t take(nsnt_control_task_t *task)
    {
        nsnt_can_operator_out_t out{};
        EXPECT_EQ(nsnt_can_operator_command(&op_, &link_, task, &in_, &out), 1) << "a command waited";
        nsnt_can_operator_out_t none{};
        EXPECT_EQ(nsnt_can_operator_command(&op_, &link_, task, &in_, &none), 0) << "only one";
        return out;
    }

    // One control period at now_us: the task's step, then the operator's tick.
    nsnt_can_operator_out_t period(uint32_t now_us)
    {
        in_.now_us = now_us;
        nsnt_hal_host_set_time_us(now_us);
        nsnt_hal_host_set_joint_angles(kBeta, 3, 1);
        const nsnt_pose_t q{0.0f, 0.03f, -0.02f};
        nsnt_hal_host_set_guidance_pose(&q, 1);
        (void)nsnt_control_task_step(&task_);
        return nsnt_can_operator_tick(&op_, &link_, &task_, &in_);
    }

    nsnt_can_link_t link_{};
    nsnt_can_operator_t op_{};
    nsnt_control_task_t task_{};
    nsnt_can_operator_in_t in_{};
    uint16_t counter_ = 0u;
};

TEST_F(Operator, StartBeforeArmIsRefusedArmThenStartReleasesAtTheStartsPeriod)
{
    EXPECT_EQ(nsnt_can_operator_state(&op_, &in_), NSNT_CAN_STATE_DISARMED);
    command(NSNT_CAN_COMMAND_START, 30000u);
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_REFUSED);
    EXPECT_EQ(op_.starts_refused, 1u);
    command(NSNT_CAN_COMMAND_ARM);
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_DONE);
    EXPECT_EQ(nsnt_can_operator_state(&op_, &in_), NSNT_CAN_STATE_ARMED);
    // The image runs trajectory 0 only: another id is refused.
    command(NSNT_CAN_COMMAND_START, 30000u, 1u);
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_REFUSED);
    EXPECT_EQ(op_.starts_refused, 2u);
    EXPECT_EQ(op_.start_pending, 0);
    // t = 0 at 30 ms: the periods at 10 and 20 ms keep the hold.
    command(NSNT_CAN_COMMAND_START, 30000u);
    const nsnt_can_operator_out_t s = take(&task_);
    EXPECT_EQ(s.result, NSNT_CAN_OPERATOR_DONE);
    EXPECT_EQ(s.release_hold, 0) << "not before the task reaches t = 0";
    EXPECT_EQ(op_.start_at_us, 30000u);
    EXPECT_EQ(op_.trajectory_id, 0u);
    EXPECT_EQ(period(10000u).release_hold, 0);
    EXPECT_EQ(period(20000u).release_hold, 0);
    EXPECT_EQ(nsnt_can_operator_state(&op_, &in_), NSNT_CAN_STATE_ARMED);
    const nsnt_can_operator_out_t at = period(30000u);
    EXPECT_EQ(at.release_hold, 1) << "the period of start_at_us";
    EXPECT_EQ(at.raise_faults, 0u);
    EXPECT_EQ(task_.telemetry.step, 0u) << "the task's reference at t = 0 in that period";
    EXPECT_EQ(op_.started, 1);
    EXPECT_EQ(nsnt_can_operator_state(&op_, &in_), NSNT_CAN_STATE_RUNNING);
    EXPECT_EQ(period(40000u).release_hold, 0) << "released once";
    EXPECT_EQ(op_.commands_taken, 2u);
    EXPECT_EQ(op_.commands_refused, 2u);
}

TEST_F(Operator, AStartIsRefusedMovingWithAFaultLatchedOrPendingOrAtATimeTheTaskRefuses)
{
    command(NSNT_CAN_COMMAND_ARM);
    (void)take(&task_);
    in_.standstill = 0;
    command(NSNT_CAN_COMMAND_START);
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_REFUSED) << "moving";
    in_.standstill = 1;
    in_.latched = 1;
    command(NSNT_CAN_COMMAND_START);
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_REFUSED) << "a latched stop";
    in_.latched = 0;
    in_.pending = 1;
    command(NSNT_CAN_COMMAND_START);
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_REFUSED) << "a fault waiting to latch";
    in_.pending = 0;
    in_.now_us = 5000000u;
    nsnt_hal_host_set_time_us(in_.now_us);
    command(NSNT_CAN_COMMAND_START, 5000000u - 2000000u);
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_REFUSED) << "2 s stale";
    command(NSNT_CAN_COMMAND_START, 5000000u + 20000000u);
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_REFUSED) << "20 s ahead";
    EXPECT_EQ(op_.starts_refused, 5u);
    EXPECT_EQ(op_.start_pending, 0);
    EXPECT_EQ(task_.clock, NSNT_TASK_CLOCK_FREE) << "the task's reference untouched";
}

TEST_F(Operator, AFaultOrAStopWhileTheStartWaitsCancelsIt)
{
    command(NSNT_CAN_COMMAND_ARM);
    (void)take(&task_);
    command(NSNT_CAN_COMMAND_START, 20000u);
    (void)take(&task_);
    (void)period(10000u);
    in_.pending = 1; // e.g. a deadline fault found by the fast loop
    const nsnt_can_operator_out_t at = period(20000u);
    EXPECT_EQ(at.release_hold, 0) << "no release over a fault";
    EXPECT_EQ(op_.starts_cancelled, 1u);
    EXPECT_EQ(op_.holding, 1);
    in_.pending = 0;
    // A stop before t = 0 ends the waiting start as well.
    command(NSNT_CAN_COMMAND_START, 60000u);
    (void)take(&task_);
    command(NSNT_CAN_COMMAND_STOP);
    EXPECT_EQ(take(&task_).raise_faults, NSNT_TARGET_FAULT_OPERATOR_STOP);
    EXPECT_EQ(op_.start_pending, 0);
    for (uint32_t t = 30000u; t <= 80000u; t += 10000u) {
        EXPECT_EQ(period(t).release_hold, 0) << "at " << t << " us";
    }
    EXPECT_EQ(op_.holding, 1);
}

TEST_F(Operator, StopsRaiseTheirFaultsAndReArmIsAnOutputInOrder)
{
    command(NSNT_CAN_COMMAND_EMERGENCY_STOP);
    command(NSNT_CAN_COMMAND_REARM);
    nsnt_can_operator_out_t out{};
    ASSERT_EQ(nsnt_can_operator_command(&op_, &link_, &task_, &in_, &out), 1);
    EXPECT_EQ(out.raise_faults, NSNT_TARGET_FAULT_OPERATOR_ESTOP) << "first the stop";
    EXPECT_EQ(out.rearm, 0);
    ASSERT_EQ(nsnt_can_operator_command(&op_, &link_, &task_, &in_, &out), 1);
    EXPECT_EQ(out.raise_faults, 0u);
    EXPECT_EQ(out.rearm, 1) << "then the re-arm";
    EXPECT_EQ(out.result, NSNT_CAN_OPERATOR_DONE);
    command(NSNT_CAN_COMMAND_STOP);
    EXPECT_EQ(take(&task_).raise_faults, NSNT_TARGET_FAULT_OPERATOR_STOP);
}

TEST_F(Operator, AStartWithoutATaskReleasesAtOnce)
{
    command(NSNT_CAN_COMMAND_ARM);
    (void)take(nullptr);
    command(NSNT_CAN_COMMAND_START, 123u);
    const nsnt_can_operator_out_t out = take(nullptr);
    EXPECT_EQ(out.result, NSNT_CAN_OPERATOR_DONE);
    EXPECT_EQ(out.release_hold, 1);
    EXPECT_EQ(op_.holding, 0);
}

TEST_F(Operator, ALostPcHeartbeatStopsOnlyAMovingVehicle)
{
    const nsnt_can_frame_t hb = frame(NSNT_CAN_MSG_HEARTBEAT_PC, 1u, {});
    ASSERT_EQ(nsnt_can_link_receive(&link_, &hb, 0u, 1).error, NSNT_CAN_OK);
    in_.now_us = 300000u;
    EXPECT_EQ(nsnt_can_operator_tick(&op_, &link_, &task_, &in_).raise_faults, 0u);
    EXPECT_EQ(op_.pc_state, NSNT_CAN_LINK_PC_ALIVE) << "at the timeout itself";
    in_.now_us = 300001u;
    EXPECT_EQ(nsnt_can_operator_tick(&op_, &link_, &task_, &in_).raise_faults, 0u) << "standing: only reported";
    EXPECT_EQ(op_.pc_state, NSNT_CAN_LINK_PC_LOST);
    in_.standstill = 0;
    EXPECT_EQ(nsnt_can_operator_tick(&op_, &link_, &task_, &in_).raise_faults, NSNT_TARGET_FAULT_LINK_LOST);
}

TEST_F(Operator, AParameterWriteAtStandstillChangesTheGainAndIsCounted)
{
    const nsnt_can_link_parameter_t *k0 = nsnt_can_link_parameter(1u);
    ASSERT_NE(k0, nullptr);
    ASSERT_EQ(k0->tunable, NSNT_TUNE_OUTER_K0);
    parameter_write(k0->id, 45000000); // 45 1/m^2
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_DONE);
    EXPECT_FLOAT_EQ(task_.cfg.outer.samson.k0_pm2, 45.0f);
    EXPECT_EQ(op_.parameters_applied, 1u);
    // Taken by the link at standstill, but the vehicle moves by the time it is applied.
    parameter_write(k0->id, 60000000);
    in_.standstill = 0;
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_REFUSED);
    in_.standstill = 1;
    // A fault waiting to latch.
    in_.pending = 1;
    parameter_write(k0->id, 60000000);
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_REFUSED);
    in_.pending = 0;
    EXPECT_FLOAT_EQ(task_.cfg.outer.samson.k0_pm2, 45.0f) << "unchanged";
    EXPECT_EQ(op_.parameters_refused, 2u);
    EXPECT_EQ(op_.parameters_applied, 1u);
}

TEST_F(Operator, AWriteTheTasksCheckRefusesChangesNothingAndIsCounted)
{
    // The task runs without its estimator: an estimator gain has nothing to
    // change, although the link's bounds took it.
    const nsnt_can_link_parameter_t *gain = nsnt_can_link_parameter(3u);
    ASSERT_NE(gain, nullptr);
    ASSERT_EQ(gain->tunable, NSNT_TUNE_ESTIMATOR_GAIN_POSITION);
    parameter_write(gain->id, 500000);
    EXPECT_EQ(take(&task_).result, NSNT_CAN_OPERATOR_REFUSED);
    EXPECT_EQ(op_.parameters_refused, 1u);
    // Out of the link's bounds: refused there, never reaches the operator.
    parameter_write(gain->id, 2000000);
    nsnt_can_operator_out_t out{};
    EXPECT_EQ(nsnt_can_operator_command(&op_, &link_, &task_, &in_, &out), 0);
    EXPECT_EQ(link_.refused[NSNT_CAN_LINK_REFUSED_PARAMETER_BOUNDS], 1u);
    // No task at all.
    parameter_write(1u, 45000000);
    EXPECT_EQ(take(nullptr).result, NSNT_CAN_OPERATOR_REFUSED);
    EXPECT_EQ(op_.parameters_refused, 2u);
    EXPECT_EQ(op_.parameters_applied, 0u);
    EXPECT_FLOAT_EQ(task_.cfg.outer.samson.k0_pm2, nsnt_ea_controller.outer.samson.k0_pm2);
}

TEST_F(Operator, TheHeartbeatStateFollowsTheBackendsView)
{
    EXPECT_EQ(nsnt_can_operator_state(&op_, &in_), NSNT_CAN_STATE_DISARMED);
    in_.latched = 1;
    EXPECT_EQ(nsnt_can_operator_state(&op_, &in_), NSNT_CAN_STATE_LATCHED);
    in_.stopping = 1;
    EXPECT_EQ(nsnt_can_operator_state(&op_, &in_), NSNT_CAN_STATE_STOPPING);
    nsnt_can_operator_t free_running{};
    nsnt_can_operator_init(&free_running, 0);
    in_.latched = 0;
    in_.stopping = 0;
    EXPECT_EQ(nsnt_can_operator_state(&free_running, &in_), NSNT_CAN_STATE_RUNNING) << "no hold configured";
}

} // namespace

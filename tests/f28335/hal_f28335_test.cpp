// The F28335 backend end to end on RAM registers: start-up, the fast loop
// (eQEP -> firmware wheel PI -> PWM), the split watchdog keys, the overrun
// and missed-slot paths with a fake clock, CAN receive, the HAL functions,
// the 100 Hz task on top, and the robot's configuration.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "nsnt_f28_board_fixture.hpp"
#include "nsnt_f28_test_support.hpp"
#include "nsnt/control_task.h"
#include "nsnt/f28335/board.h"
#include "nsnt/f28335/can_queue.h"
#include "nsnt/f28335/clock.h"
#include "nsnt/f28335/cpu_timer.h"
#include "nsnt/f28335/gpio.h"
#include "nsnt/f28335/regs/cpu_timer_regs.h"
#include "nsnt/f28335/regs/ecan_regs.h"
#include "nsnt/f28335/regs/epwm_regs.h"
#include "nsnt/f28335/regs/eqep_regs.h"
#include "nsnt/f28335/regs/gpio_regs.h"
#include "nsnt/f28335/regs/pie_regs.h"
#include "nsnt/f28335/regs/spi_regs.h"
#include "nsnt/f28335/regs/sysctrl_regs.h"
#include "nsnt/f28335/robot_config.h"
#include "nsnt/f28335/stack_use.h"

namespace {
void control_isr() {}
void fast_isr() {}
void can_isr() {}
void illegal_isr() {}
void unexpected_isr() {}
const nsnt_f28_isr_set_t kIsrs = {control_isr, fast_isr, can_isr, illegal_isr, unexpected_isr};
const uint32_t kFastCycles = 150000u;

class HalF28335 : public ::testing::Test {
protected:
    void SetUp() override
    {
        clear_all_registers();
        protect_reset();
        nsnt_f28_poll_hook = hardware;
        now_ = 0u;
    }

    // Start-up with the DBC's identifiers, then the operator's arm and start
    // (without them the robot's configuration keeps the drives cut).
    uint16_t boot(bool started = true)
    {
        const uint16_t faults =
            nsnt_f28_board_init(&nsnt_f28_robot_hal, &kIsrs, NSNT_CAN_ID_CAMERA_POSE, NSNT_CAN_ID_OPERATOR_COMMAND);
        if (started && faults == 0u) {
            pc_arm_and_start(counter_);
        }
        return faults;
    }
    uint16_t counter_ = 0u; // the PC's command counter

    // Plays both eQEPs: the counters advance by what the wheels turn at
    // speed_radps in one 1 ms fast period.
    void wheels_turn(float speed_radps)
    {
        const float counts = speed_radps / 6.28318530718f * 94000.0f * 0.001f;
        const auto d = static_cast<int32_t>(std::lround(counts));
        nsnt_f28_eqep1_regs.QPOSCNT = nsnt_f28_eqep1_regs.QPOSCNT + static_cast<uint32_t>(d);
        nsnt_f28_eqep2_regs.QPOSCNT = nsnt_f28_eqep2_regs.QPOSCNT - static_cast<uint32_t>(d); // mirrored
    }

    // One fast-loop run of run_cycles at the next 1 ms tick of the fake clock.
    void fast(uint32_t run_cycles = 20000u)
    {
        now_ += kFastCycles;
        nsnt_f28_cpu_timer2_regs.TIM = ~now_;
        nsnt_f28_hal_fast_step(now_);
        nsnt_f28_hal_fast_done(now_ + run_cycles);
    }

    // Runs ms fast ticks with the wheels at speed_radps and an on-time
    // control step every 10 ticks (without it the missed-slot fault trips).
    void run_ms(int ms, float speed_radps)
    {
        for (int i = 0; i < ms; ++i) {
            wheels_turn(speed_radps);
            fast();
            if (g_nsnt_f28_hal.fast_ticks % 10u == 0u) {
                nsnt_f28_hal_control_begin(now_);
                nsnt_f28_hal_control_end(now_ + 1000u);
            }
        }
    }

    uint32_t now_ = 0u;
};
} // namespace

TEST_F(HalF28335, StartUpProgramsEveryBlock)
{
    ASSERT_EQ(boot(), 0u);
    EXPECT_EQ(nsnt_f28_cpu_timer0_regs.PRD, 1499999u);
    EXPECT_EQ(nsnt_f28_cpu_timer1_regs.PRD, 149999u);
    EXPECT_EQ(nsnt_f28_cpu_timer2_regs.PRD, 0xFFFFFFFFu);
    EXPECT_EQ(nsnt_f28_cpu_timer0_regs.TCR & NSNT_F28_TCR_TSS, 0u) << "started";
    EXPECT_NE(nsnt_f28_cpu_timer0_regs.TCR & NSNT_F28_TCR_TIE, 0u);
    EXPECT_EQ(nsnt_f28_cpu_timer2_regs.TCR & NSNT_F28_TCR_TIE, 0u);
    EXPECT_EQ(nsnt_f28_pie_vect_table.vector[NSNT_F28_VEC_TINT0], &control_isr);
    EXPECT_EQ(nsnt_f28_pie_vect_table.vector[NSNT_F28_VEC_TINT1], &fast_isr);
    EXPECT_EQ(nsnt_f28_pie_vect_table.vector[NSNT_F28_VEC_ECAN0INTA], &can_isr);
    EXPECT_EQ(nsnt_f28_pie_vect_table.vector[NSNT_F28_VEC_ILLEGAL], &illegal_isr);
    EXPECT_EQ(nsnt_f28_pie_vect_table.vector[NSNT_F28_VEC_TINT0 + 1u], &unexpected_isr);
    EXPECT_EQ(nsnt_f28_pie_ctrl_regs.group[0].IER, 0x0040u);
    EXPECT_EQ(nsnt_f28_pie_ctrl_regs.group[8].IER, 0x0010u);
    EXPECT_EQ(nsnt_f28_sysctrl_regs.PLLCR, 10u);
    EXPECT_EQ(nsnt_f28_sysctrl_regs.WDCR, 0x002Bu) << "watchdog on last";
    EXPECT_EQ(nsnt_f28_epwm1_regs.TBPRD, 7499u);
    EXPECT_EQ(nsnt_f28_epwm2_regs.AQCSFRC, NSNT_F28_AQCSFRC_CSFA_LOW);
    EXPECT_EQ(nsnt_f28_eqep1_regs.QEPCTL & NSNT_F28_QEPCTL_UTE, 0u) << "unit timer off: the speed is counts over time";
    EXPECT_EQ(nsnt_f28_spia_regs.SPIBRR, 74u);
    EXPECT_EQ(nsnt_f28_ecana_regs.CANME, 0x0FFF003Fu); // operator 0..1, camera 2..5, transmit 16..27
    for (uint16_t k = 0; k < NSNT_F28_TX_SINGLES; ++k) {
        EXPECT_EQ((nsnt_f28_ecana_mboxes.mbox[16u + k].MSGID >> 18) & 0x7FFu,
                  nsnt_can_messages[NSNT_CAN_MSG_TELEMETRY_STATUS + k].id)
            << "transmit mailbox " << k;
    }
    EXPECT_EQ((nsnt_f28_ecana_mboxes.mbox[16u + NSNT_F28_TX_HEARTBEAT].MSGID >> 18) & 0x7FFu,
              NSNT_CAN_ID_HEARTBEAT_DSP);
    EXPECT_EALLOW_BALANCED();
}

TEST_F(HalF28335, WatchdogResetAtBootKeepsTheDrivesOff)
{
    nsnt_f28_sysctrl_regs.WDCR = NSNT_F28_WDCR_WDFLAG;
    ASSERT_EQ(boot(), NSNT_F28_FAULT_WATCHDOG_RESET);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    fast();
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 0);
    EXPECT_EQ(nsnt_f28_gpio_data_regs.GPACLEAR & (1u << NSNT_F28_PIN_DRIVE_EN), 1u << NSNT_F28_PIN_DRIVE_EN);
    EXPECT_EQ(nsnt_f28_epwm1_regs.AQCSFRC, NSNT_F28_AQCSFRC_CSFA_LOW);
}

TEST_F(HalF28335, ClockFailureIsAFaultNotAHang)
{
    nsnt_f28_poll_hook = nullptr; // the PLL never locks, CCE never comes
    EXPECT_EQ(boot(), NSNT_F28_FAULT_CLOCK);
    EXPECT_EQ(nsnt_f28_host_protect.eallow_open, 0);
}

TEST_F(HalF28335, FastLoopRunsTheFirmwarePiIntoThePwm)
{
    ASSERT_EQ(boot(), 0u);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    wheels_turn(0.0f);
    fast(); // first latch: no speed yet, the PI sees NaN and outputs 0 V
    EXPECT_EQ(g_nsnt_f28_hal.pwm_right.cmpa, 0u);
    uint16_t last = 0u;
    for (int i = 0; i < 3; ++i) {
        wheels_turn(0.0f);
        fast();
        EXPECT_GT(g_nsnt_f28_hal.pwm_right.cmpa, last) << "integrating a 5 rad/s error";
        last = g_nsnt_f28_hal.pwm_right.cmpa;
    }
    EXPECT_EQ(nsnt_f28_epwm1_regs.CMPA, last);
    EXPECT_EQ(nsnt_f28_epwm1_regs.AQCSFRC, NSNT_F28_AQCSFRC_CSFA_NONE);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 1);
    EXPECT_EQ(g_nsnt_f28_hal.pwm_right.forward, 1);
    // RAM keeps only the last write: ENABLE was the last SET, left DIR the last CLEAR.
    EXPECT_EQ(nsnt_f28_gpio_data_regs.GPASET, 1u << NSNT_F28_PIN_DRIVE_EN);
    EXPECT_EQ(nsnt_f28_gpio_data_regs.GPACLEAR, 1u << NSNT_F28_PIN_DIR_LEFT) << "left mirrored: DIR low forward";
    EXPECT_NEAR(g_nsnt_f28_hal.voltage_right_V, g_nsnt_f28_hal.voltage_left_V, 1e-5f);
}

TEST_F(HalF28335, SaturationAndAntiWindupThroughTheHal)
{
    ASSERT_EQ(boot(), 0u);
    nsnt_hal_write_wheel_speeds(15.0f, 15.0f); // stalled wheel: P alone gives 15 V, the integral the rest
    run_ms(3000, 0.0f);
    ASSERT_EQ(g_nsnt_f28_hal.deadline.faults, 0u);
    EXPECT_EQ(g_nsnt_f28_hal.pwm_right.limited, 0) << "the PI limits first, at what 95 % duty delivers";
    EXPECT_GE(g_nsnt_f28_hal.pwm_right.cmpa, 7031u); // within one integration step (0.3 V) of 95 %
    EXPECT_LE(g_nsnt_f28_hal.pwm_right.cmpa, 7125u);
    // Without anti-windup 3 s of a 15 rad/s error at ki = 20 would be 900 V;
    // conditional integration stops within one step (ki e dt = 0.3 V) of the limit.
    EXPECT_NEAR(g_nsnt_f28_hal.fast.pi_right.integrator_V, 22.8f - 15.0f, 0.31f) << "integrator stops at the limit";
    // Saturated now: 40 rad/s more setpoint adds nothing to the integral.
    nsnt_hal_write_wheel_speeds(55.0f, 55.0f);
    const float before = g_nsnt_f28_hal.fast.pi_right.integrator_V;
    run_ms(500, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.fast.pi_right.saturated, 1);
    EXPECT_EQ(g_nsnt_f28_hal.pwm_right.cmpa, 7125u) << "95 % duty";
    EXPECT_LE(g_nsnt_f28_hal.fast.pi_right.integrator_V, before + 1e-4f);
    // The wheel now spins faster than the new setpoint: the output must come
    // off the limit at once, not after unwinding 3 s of integral.
    nsnt_hal_write_wheel_speeds(1.0f, 1.0f);
    wheels_turn(20.0f);
    fast();
    EXPECT_LT(g_nsnt_f28_hal.voltage_right_V, 10.0f);
}

TEST_F(HalF28335, WatchdogKeysSplitBetweenTheLoops)
{
    ASSERT_EQ(boot(), 0u);
    fast();
    EXPECT_EQ(nsnt_f28_sysctrl_regs.WDKEY, 0x0055u);
    nsnt_f28_hal_control_begin(now_);
    nsnt_f28_hal_control_end(now_ + 1000u);
    EXPECT_EQ(nsnt_f28_sysctrl_regs.WDKEY, 0x00AAu);
}

// A dead control task: the missed-slot fault latches the fast loop's stop,
// and from that tick on the fast loop writes both watchdog keys every tick,
// so the counter (17.5 ms) never expires before the ramp has run to its end
// and the drives are cut. Before the fault only 0x55 is written: the
// counter runs.
TEST_F(HalF28335, AStuckTaskRampsToTheEndWithoutAWatchdogReset)
{
    ASSERT_EQ(boot(), 0u);
    const uint32_t timeout_us = nsnt_f28_watchdog_timeout_us(NSNT_F28_OSCCLK_HZ, NSNT_F28_WDPS);
    nsnt_hal_write_wheel_speeds(3.0f, 3.0f);
    run_ms(100, 3.0f); // ends with an on-time control step: the counter was just cleared
    ASSERT_EQ(g_nsnt_f28_hal.deadline.faults, 0u);
    uint32_t last_clear_us = g_nsnt_f28_hal.clock.now_us;
    uint32_t longest_gap_us = 0u;
    int ticks_before_fault = 0;
    int ramp_ticks = 0;
    int cut_ticks = 0;
    const int max_ticks = 100 + static_cast<int>(1000.0f * nsnt_f28_robot_hal.stop_ramp_s);
    for (int i = 0; i < max_ticks && cut_ticks < 20; ++i) {
        const uint32_t clears = nsnt_f28_host_watchdog.clears;
        const uint32_t keys = nsnt_f28_host_watchdog.keys;
        wheels_turn(3.0f * g_nsnt_f28_hal.stop_factor);
        fast(); // no control step completes any more
        const uint32_t now_us = g_nsnt_f28_hal.clock.now_us;
        if (nsnt_f28_host_watchdog.clears != clears) {
            longest_gap_us = std::max(longest_gap_us, now_us - last_clear_us);
            last_clear_us = now_us;
        }
        if ((g_nsnt_f28_hal.deadline.faults & NSNT_F28_FAULT_TASK_MISSED) == 0u) {
            ++ticks_before_fault;
            EXPECT_EQ(nsnt_f28_host_watchdog.clears, clears) << "tick " << i << ": only the 0x55 key";
            EXPECT_EQ(nsnt_f28_sysctrl_regs.WDKEY, 0x0055u);
            continue;
        }
        EXPECT_EQ(nsnt_f28_host_watchdog.keys, keys + 2u) << "tick " << i << ": both keys";
        EXPECT_EQ(nsnt_f28_host_watchdog.clears, clears + 1u) << "tick " << i << ": the counter cleared";
        EXPECT_EQ(nsnt_f28_sysctrl_regs.WDKEY, 0x00AAu);
        if (g_nsnt_f28_hal.drives_enabled) {
            ++ramp_ticks;
        } else {
            ++cut_ticks;
        }
    }
    EXPECT_EQ(ticks_before_fault, static_cast<int>(nsnt_f28_robot_hal.deadline.late_ticks));
    EXPECT_LT(longest_gap_us, timeout_us) << "the watchdog would have reset the chip mid-stop";
    EXPECT_EQ(ramp_ticks, static_cast<int>(std::lround(1000.0f * nsnt_f28_robot_hal.stop_ramp_s)) - 1)
        << "the whole ramp ran with the drives on";
    EXPECT_EQ(cut_ticks, 20) << "then the drives were cut, and the watchdog is still served";
    EXPECT_EQ(g_nsnt_f28_hal.watchdog_fast_clears, static_cast<uint32_t>(ramp_ticks + cut_ticks));
    EXPECT_EQ(nsnt_f28_gpio_data_regs.GPACLEAR & (1u << NSNT_F28_PIN_DRIVE_EN), 1u << NSNT_F28_PIN_DRIVE_EN);
}

// A stalled fast loop: the control task still ends its steps with 0xAA, but
// without the fast loop's 0x55 no sequence completes and the counter runs
// out, whether or not a stop is latched.
TEST_F(HalF28335, AStalledFastLoopLetsTheWatchdogExpire)
{
    ASSERT_EQ(boot(), 0u);
    run_ms(20, 0.0f);
    const uint32_t clears = nsnt_f28_host_watchdog.clears;
    for (int slot = 0; slot < 3; ++slot) {
        now_ += 10u * kFastCycles; // 10 ms without a fast tick
        nsnt_f28_hal_control_begin(now_);
        nsnt_f28_hal_control_end(now_ + 1000u);
        EXPECT_EQ(nsnt_f28_sysctrl_regs.WDKEY, 0x00AAu) << "the task's key is written";
    }
    EXPECT_EQ(nsnt_f28_host_watchdog.clears, clears) << "30 ms without a cleared counter: the watchdog resets";
    // The same with a latched stop: the fast loop's 0xAA needs the fast loop.
    nsnt_f28_hal_unexpected_interrupt();
    fast();
    ASSERT_EQ(g_nsnt_f28_hal.fast.stopping, 1);
    const uint32_t stopping_clears = nsnt_f28_host_watchdog.clears;
    for (int slot = 0; slot < 3; ++slot) {
        now_ += 10u * kFastCycles;
        nsnt_f28_hal_control_begin(now_);
        nsnt_f28_hal_control_end(now_ + 1000u);
    }
    EXPECT_EQ(nsnt_f28_host_watchdog.clears, stopping_clears);
}

// The illegal-instruction trap: the outputs go low at once, in the trap,
// not at the next fast tick; the fault latches, and should the fast loop
// ever run again the fault policy keeps the drives cut.
TEST_F(HalF28335, TheIllegalInstructionTrapCutsTheDrivesAtOnce)
{
    ASSERT_EQ(boot(), 0u);
    nsnt_hal_write_wheel_speeds(3.0f, 3.0f);
    run_ms(50, 3.0f);
    ASSERT_EQ(g_nsnt_f28_hal.drives_enabled, 1);
    ASSERT_NE(nsnt_f28_epwm1_regs.AQCSFRC, NSNT_F28_AQCSFRC_CSFA_LOW) << "driving before the trap";
    nsnt_f28_gpio_data_regs.GPACLEAR = 0u;
    nsnt_f28_hal_illegal_trap();
    EXPECT_EQ(nsnt_f28_epwm1_regs.AQCSFRC, NSNT_F28_AQCSFRC_CSFA_LOW);
    EXPECT_EQ(nsnt_f28_epwm2_regs.AQCSFRC, NSNT_F28_AQCSFRC_CSFA_LOW);
    EXPECT_EQ(nsnt_f28_gpio_data_regs.GPACLEAR & (1u << NSNT_F28_PIN_DRIVE_EN), 1u << NSNT_F28_PIN_DRIVE_EN);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 0);
    EXPECT_EQ(g_nsnt_f28_hal.deadline.faults, NSNT_F28_FAULT_ILLEGAL_INSTR);
    EXPECT_EQ(g_nsnt_f28_hal.illegal_traps, 1u);
    wheels_turn(3.0f);
    fast();
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 0) << "cut, not a ramp with the drives on";
    EXPECT_FLOAT_EQ(g_nsnt_f28_hal.stop_factor, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.fast.latched_target, NSNT_F28_FAULT_ILLEGAL_INSTR);
}

// The stack's high-water mark, measured at the end of every control step on
// a RAM array painted as the start-up paints the real one.
TEST_F(HalF28335, TheControlStepEndMeasuresTheStackHighWater)
{
    ASSERT_EQ(boot(), 0u);
    static uint16_t stack[128];
    std::fill(std::begin(stack), std::end(stack), 0u);
    nsnt_f28_stack_paint(stack + 10, stack + 128); // the painter's frame: 10 words
    nsnt_f28_hal_set_stack(stack, stack + 128);
    EXPECT_EQ(g_nsnt_f28_hal.stack_words, 128u);
    EXPECT_EQ(g_nsnt_f28_hal.stack_used_words, 10u);
    for (int i = 0; i < 40; ++i) {
        stack[i] = 0x1234u; // a deep call
    }
    EXPECT_EQ(g_nsnt_f28_hal.stack_used_words, 10u) << "measured at the step end only";
    nsnt_f28_hal_control_begin(now_);
    nsnt_f28_hal_control_end(now_ + 1000u);
    EXPECT_EQ(g_nsnt_f28_hal.stack_used_words, 40u);
}

TEST_F(HalF28335, OverrunStopsTheWheelsWithAFakeClock)
{
    ASSERT_EQ(boot(), 0u);
    nsnt_hal_write_wheel_speeds(3.0f, 3.0f);
    run_ms(100, 3.0f);
    ASSERT_EQ(g_nsnt_f28_hal.deadline.faults, 0u);
    nsnt_f28_hal_control_begin(now_);
    nsnt_f28_hal_control_end(now_ + 1200001u); // 8.0 ms + 1 cycle: over the 80 % budget
    EXPECT_EQ(g_nsnt_f28_hal.deadline.faults, NSNT_F28_FAULT_TASK_OVERRUN);
    EXPECT_EQ(g_nsnt_f28_hal.perf_task.max_cycles, 1200001u);
    // The next period's telemetry_timing: that step's run time and one miss.
    nsnt_f28_ecana_regs.CANTRS = 0u; // earlier frames went out (RAM does not clear it)
    const nsnt_telemetry_t tm{};
    nsnt_hal_publish_telemetry(&tm);
    nsnt_can_values_t v{};
    ASSERT_EQ(pc_decode_mailbox(16u + 6u, v), NSNT_CAN_OK);
    ASSERT_EQ(v.message, NSNT_CAN_MSG_TELEMETRY_TIMING);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_TIMING_TASK_EXEC_US], 1200001 / 150);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_TIMING_DEADLINE_MISSES], 1);
    ASSERT_EQ(pc_decode_mailbox(16u + NSNT_F28_TX_TELEMETRY, v), NSNT_CAN_OK);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_STATUS_TARGET_FAULTS], NSNT_TARGET_FAULT_TASK_OVERRUN);
    int ticks = 0;
    while (g_nsnt_f28_hal.drives_enabled && ticks < 2000) {
        wheels_turn(3.0f);
        fast();
        nsnt_f28_hal_control_begin(now_);
        nsnt_f28_hal_control_end(now_ + 1000u); // back on time: still latched
        ++ticks;
    }
    EXPECT_NEAR(ticks, 1000, 2) << "1 s controlled stop";
    EXPECT_EQ(nsnt_f28_epwm1_regs.AQCSFRC, NSNT_F28_AQCSFRC_CSFA_LOW);
    EXPECT_NE(nsnt_f28_gpio_data_regs.GPACLEAR & (1u << NSNT_F28_PIN_DRIVE_EN), 0u);
}

TEST_F(HalF28335, MissedSlotLatchesFromTheFastLoop)
{
    ASSERT_EQ(boot(), 0u);
    for (int i = 0; i < 15; ++i) {
        fast();
    }
    EXPECT_EQ(g_nsnt_f28_hal.deadline.faults, 0u);
    fast();
    EXPECT_EQ(g_nsnt_f28_hal.deadline.faults, NSNT_F28_FAULT_TASK_MISSED);
}

TEST_F(HalF28335, FastLoopOverrunLatches)
{
    ASSERT_EQ(boot(), 0u);
    fast(75001u);
    EXPECT_EQ(g_nsnt_f28_hal.deadline.faults, NSNT_F28_FAULT_FAST_OVERRUN);
}

TEST_F(HalF28335, TimeFromTheFreeRunningCounter)
{
    ASSERT_EQ(boot(), 0u);
    nsnt_f28_cpu_timer2_regs.TIM = ~(now_ + 150u * 1234u);
    EXPECT_EQ(nsnt_hal_time_us(), 1234u);
    EXPECT_EQ(nsnt_f28_host_protect.critical_depth, 0);
    EXPECT_GT(nsnt_f28_host_protect.critical_count, 0u);
}

TEST_F(HalF28335, JointAnglesNeedFreshFramesFromEveryEncoder)
{
    ASSERT_EQ(boot(), 0u);
    float beta[3] = {};
    EXPECT_EQ(nsnt_hal_read_joint_angles(beta, 3u), NSNT_ERR_SENSOR) << "nothing read yet";
    EXPECT_EQ(nsnt_hal_read_joint_angles(beta, 4u), NSNT_ERR_SENSOR) << "only 3 fitted";
    // A valid 18-bit frame whose two 9-bit halves are equal (RAM has one RXBUF word).
    nsnt_f28_spia_regs.SPIFFRX = static_cast<uint16_t>(2u << NSNT_F28_SPIFFRX_RXFFST_SHIFT);
    nsnt_f28_spia_regs.SPIRXBUF = 0x1C4u; // 1 1100 0100: lead 1 ... E 1, trailing 00
    for (int i = 0; i < 4; ++i) {
        fast();
    }
    ASSERT_EQ(nsnt_hal_read_joint_angles(beta, 3u), NSNT_OK);
    EXPECT_FLOAT_EQ(beta[0], beta[1]);
    EXPECT_GT(std::fabs(beta[0]), 0.0f);
    // The data line breaks (all ones): stale after stale_ticks.
    nsnt_f28_spia_regs.SPIRXBUF = 0x1FFu;
    for (int i = 0; i < 12; ++i) {
        fast();
    }
    EXPECT_EQ(nsnt_hal_read_joint_angles(beta, 3u), NSNT_ERR_SENSOR);
    EXPECT_GT(g_nsnt_f28_hal.joint[0].err_line, 0u);
}

TEST(JointAngle, ZeroOffsetAndTheShortWayRound)
{
    const float pi = 3.14159265f;
    EXPECT_FLOAT_EQ(nsnt_f28_joint_angle_rad(8192u, 8192u, 14u, 0), 0.0f);
    EXPECT_FLOAT_EQ(nsnt_f28_joint_angle_rad(8192u + 4096u, 8192u, 14u, 0), pi / 2.0f);
    EXPECT_FLOAT_EQ(nsnt_f28_joint_angle_rad(8192u - 4096u, 8192u, 14u, 0), -pi / 2.0f);
    EXPECT_FLOAT_EQ(nsnt_f28_joint_angle_rad(0u, 8192u, 14u, 0), pi) << "(-pi, pi]";
    EXPECT_NEAR(nsnt_f28_joint_angle_rad(16383u, 100u, 14u, 0), -101.0f * 2.0f * pi / 16384.0f, 1e-6f);
    EXPECT_FLOAT_EQ(nsnt_f28_joint_angle_rad(8192u + 4096u, 8192u, 14u, 1), -pi / 2.0f);
}

namespace {
// A stand-in decoder: x in bytes 0..1 [mm], arrival time as capture time.
// Plays CANRMP for the receive interrupt, which checks it once per pass
// (through the poll hook): check k shows rmp_script[k] (then nothing
// pending), so a test says which frames arrive while a pass runs. RAM does
// not clear on a write of 1, so the hook also records what the driver wrote
// before each check (rmp_written[k]: CANRMP as the previous pass left it).
std::vector<uint32_t> rmp_script;
std::vector<uint32_t> rmp_written;
bool rmp_forever = false; // true: the last entry stays pending for ever
void play_rmp()
{
    const size_t k = rmp_written.size();
    rmp_written.push_back(static_cast<uint32_t>(nsnt_f28_ecana_regs.CANRMP));
    if (k < rmp_script.size()) {
        nsnt_f28_ecana_regs.CANRMP = rmp_script[k];
    } else {
        nsnt_f28_ecana_regs.CANRMP = rmp_forever && !rmp_script.empty() ? rmp_script.back() : 0u;
    }
}
void script_rmp(std::vector<uint32_t> script, bool forever = false)
{
    rmp_script = std::move(script);
    rmp_written.clear();
    rmp_forever = forever;
    nsnt_f28_poll_hook = play_rmp;
}
} // namespace

TEST_F(HalF28335, ACameraPosePairOverEcanReachesTheHalWithItsCaptureTime)
{
    ASSERT_EQ(boot(), 0u);
    // Operator mailboxes 0..1 and camera 2..5 share an id each: all but the
    // lowest of each group (searched last) are overwrite-protected, so a
    // burst spreads over them instead of overwriting one.
    EXPECT_EQ(nsnt_f28_ecana_regs.CANOPC, (1u << 1) | (1u << 3) | (1u << 4) | (1u << 5));
    EXPECT_EQ(nsnt_f28_ecana_mboxes.mbox[2].MSGID & 0x1FFC0000u, NSNT_CAN_ID_CAMERA_POSE << 18);
    nsnt_pose_t z{};
    uint32_t cap = 0;
    EXPECT_EQ(nsnt_hal_read_camera_pose(&z, &cap), NSNT_ERR_NO_DATA);
    pc_deliver(3u, pc_frame(NSNT_CAN_MSG_CAMERA_POSE, 1u,
                            {{NSNT_CAN_SIG_CAMERA_POSE_X, 300},
                             {NSNT_CAN_SIG_CAMERA_POSE_Y, -1250},
                             {NSNT_CAN_SIG_CAMERA_POSE_HEADING, 5000}}));
    EXPECT_EQ(nsnt_hal_read_camera_pose(&z, &cap), NSNT_ERR_NO_DATA) << "half a pair waits for its twin";
    pc_deliver(2u,
               pc_frame(NSNT_CAN_MSG_CAMERA_POSE_TIME, 1u, {{NSNT_CAN_SIG_CAMERA_POSE_TIME_CAPTURE_TIME_US, 123456}}));
    ASSERT_EQ(nsnt_hal_read_camera_pose(&z, &cap), NSNT_OK);
    EXPECT_NEAR(z.x_m, 0.3f, 1e-6f);
    EXPECT_NEAR(z.y_m, -1.25f, 1e-6f);
    EXPECT_NEAR(z.theta_rad, 0.5f, 1e-6f);
    EXPECT_EQ(cap, 123456u);
    EXPECT_EQ(nsnt_hal_read_camera_pose(&z, &cap), NSNT_ERR_NO_DATA) << "taken once";
    EXPECT_EQ(g_nsnt_f28_hal.can_rx_pass_limit, 0u);
}

// Frames that land while the interrupt reads: camera mailbox 4 (already
// passed: the camera group is read from 5 down) arrives during the first
// pass, which found only camera mailbox 2, and operator mailbox 0 during the
// second. (One new bit per pass: RAM keeps only the driver's last clearing
// write.) Each is taken by the next pass; the fourth check finds nothing.
TEST_F(HalF28335, CanReceiveTakesAFrameThatArrivesDuringThePass)
{
    ASSERT_EQ(boot(), 0u);
    auto &m = nsnt_f28_ecana_mboxes.mbox;
    for (uint16_t mb : {2u, 4u}) {
        m[mb].MSGID = NSNT_CAN_ID_CAMERA_POSE << 18;
        m[mb].MSGCTRL = 2u;
        m[mb].MDL = mb; // the mailbox number in byte 0
    }
    m[0].MSGID = NSNT_CAN_ID_HEARTBEAT_PC << 18;
    m[0].MSGCTRL = 1u;
    m[0].MDL = 0x5u;
    script_rmp({1u << 2, 1u << 4, 1u << 0});
    nsnt_f28_hal_can_rx();
    EXPECT_EQ(rmp_written.size(), 4u) << "three passes and the final check";
    EXPECT_EQ(rmp_written[1], 1u << 2) << "the first pass cleared its frame";
    EXPECT_EQ(rmp_written[2], 1u << 4);
    nsnt_f28_can_frame_t f{};
    uint32_t at = 0;
    ASSERT_EQ(nsnt_f28_can_queue_pop(&g_nsnt_f28_hal.camera_rx, &f, &at), 1);
    EXPECT_EQ(f.data[0], 2u) << "the first pass's frame first";
    ASSERT_EQ(nsnt_f28_can_queue_pop(&g_nsnt_f28_hal.camera_rx, &f, &at), 1);
    EXPECT_EQ(f.data[0], 4u) << "the frame that arrived during the pass is not stranded";
    EXPECT_EQ(nsnt_f28_can_queue_pop(&g_nsnt_f28_hal.camera_rx, &f, &at), 0);
    ASSERT_EQ(nsnt_f28_can_queue_pop(&g_nsnt_f28_hal.operator_rx, &f, &at), 1);
    EXPECT_EQ(f.id, NSNT_CAN_ID_HEARTBEAT_PC);
    EXPECT_EQ(g_nsnt_f28_hal.can_rx_pass_limit, 0u);
}

// A mailbox that never stops being pending (a babbling bus): the interrupt
// leaves after its bound, 2 passes per receive mailbox, and counts it.
TEST_F(HalF28335, CanReceiveLeavesAtItsPassLimit)
{
    ASSERT_EQ(boot(), 0u);
    nsnt_f28_ecana_mboxes.mbox[2].MSGID = NSNT_CAN_ID_CAMERA_POSE << 18;
    script_rmp({1u << 2}, true);
    nsnt_f28_hal_can_rx();
    const size_t passes = NSNT_F28_CAN_RX_PASSES_PER_MAILBOX *
                          (nsnt_f28_robot_hal.camera_mailboxes + nsnt_f28_robot_hal.operator_mailboxes);
    EXPECT_EQ(rmp_written.size(), passes + 1u) << "every pass checked, plus the check that hit the limit";
    EXPECT_EQ(g_nsnt_f28_hal.can_rx_pass_limit, 1u);
    // Bits of other mailboxes (a transmit mailbox's) are not the interrupt's.
    script_rmp({1u << 16}, true);
    nsnt_f28_hal_can_rx();
    EXPECT_EQ(rmp_written.size(), 1u);
    EXPECT_EQ(g_nsnt_f28_hal.can_rx_pass_limit, 1u);
}

TEST_F(HalF28335, ControlTaskOnTheTargetBackend)
{
    ASSERT_EQ(boot(), 0u);
    static nsnt_control_task_t task;
    ASSERT_EQ(nsnt_control_task_init(&task, &nsnt_f28_robot_controller).status, NSNT_OK);
    ASSERT_EQ(nsnt_control_task_use_estimator(&task, &nsnt_f28_robot_estimator, NSNT_F28_ROBOT_STOP_RAMP_S).status,
              NSNT_OK);
    nsnt_f28_spia_regs.SPIFFRX = static_cast<uint16_t>(2u << NSNT_F28_SPIFFRX_RXFFST_SHIFT);
    nsnt_f28_spia_regs.SPIRXBUF = 0x1C4u;
    for (int slot = 0; slot < 5; ++slot) {
        for (int i = 0; i < 10; ++i) {
            wheels_turn(0.0f);
            fast();
        }
        nsnt_f28_hal_control_begin(now_);
        const nsnt_status_t s = nsnt_control_task_step(&task);
        nsnt_f28_hal_control_end(now_ + 50000u);
        EXPECT_EQ(s, NSNT_ERR_NO_FIX) << "no camera fix: stand still";
    }
    float r = 1.0f, l = 1.0f;
    r = g_nsnt_f28_hal.setpoint_right_radps;
    l = g_nsnt_f28_hal.setpoint_left_radps;
    EXPECT_FLOAT_EQ(r, 0.0f);
    EXPECT_FLOAT_EQ(l, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.deadline.faults, 0u);
    // The telemetry frames of the last step decode (codec) with the task's values.
    nsnt_can_values_t v{};
    ASSERT_EQ(pc_decode_mailbox(16u + NSNT_F28_TX_TELEMETRY, v), NSNT_CAN_OK);
    EXPECT_EQ(v.message, NSNT_CAN_MSG_TELEMETRY_STATUS);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_STATUS_FAULTS], task.telemetry.faults);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_STATUS_STATUS], static_cast<int64_t>(task.telemetry.status));
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_STATUS_TARGET_FAULTS], 0) << "no target fault";
    ASSERT_EQ(pc_decode_mailbox(16u + 6u, v), NSNT_CAN_OK);
    EXPECT_EQ(v.message, NSNT_CAN_MSG_TELEMETRY_TIMING);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_TIMING_TASK_EXEC_US], 50000 / 150) << "the previous step's run";
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_TIMING_DEADLINE_MISSES], 0);
    ASSERT_EQ(pc_decode_mailbox(16u + NSNT_F28_TX_JOINTS, v), NSNT_CAN_OK);
    EXPECT_EQ(v.message, NSNT_CAN_MSG_TELEMETRY_JOINTS);
    ASSERT_EQ(pc_decode_mailbox(16u + NSNT_F28_TX_HEARTBEAT, v), NSNT_CAN_OK);
    EXPECT_EQ(v.message, NSNT_CAN_MSG_HEARTBEAT_DSP);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_HEARTBEAT_DSP_STATE], NSNT_CAN_STATE_RUNNING);
    ASSERT_EQ(pc_decode_mailbox(16u + NSNT_F28_TX_BOARD, v), NSNT_CAN_OK);
    EXPECT_EQ(v.message, NSNT_CAN_MSG_TELEMETRY_BOARD);
    EXPECT_EQ(g_nsnt_f28_hal.perf_task.count, 5u);
    EXPECT_EQ(g_nsnt_f28_hal.perf_task.max_cycles, 50000u);
    // A sensor fault only zeroes its period's command: nothing latches.
    nsnt_hal_report_fault(NSNT_FAULT_SENSOR);
    fast();
    EXPECT_EQ(g_nsnt_f28_hal.fast.latched_core, 0u);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 1);
    // A non-finite command latches a stop (the fault policy) ...
    nsnt_hal_report_fault(NSNT_FAULT_NONFINITE_CMD);
    fast();
    EXPECT_EQ(g_nsnt_f28_hal.fast.latched_core, NSNT_FAULT_NONFINITE_CMD);
    EXPECT_LT(g_nsnt_f28_hal.stop_factor, 1.0f);
    // ... until the operator re-arms: then it stays clear.
    nsnt_f28_hal_rearm();
    fast();
    fast();
    EXPECT_EQ(g_nsnt_f28_hal.fast.latched_core, 0u);
    EXPECT_EQ(g_nsnt_f28_hal.deadline.faults, 0u);
    EXPECT_FLOAT_EQ(g_nsnt_f28_hal.stop_factor, 1.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 1);
}

TEST(RobotConfig, PassesTheCoreChecksAndFitsTheBoard)
{
    EXPECT_EQ(nsnt_controller_cfg_check(&nsnt_f28_robot_controller).status, NSNT_OK);
    EXPECT_EQ(nsnt_estimator_check(&nsnt_f28_robot_estimator).status, NSNT_OK);
    const nsnt_f28_hal_cfg_t &h = nsnt_f28_robot_hal;
    EXPECT_EQ(nsnt_wheel_pi_check(&h.pi).status, NSNT_OK);
    const nsnt_fast_loop_cfg_t fast = {h.pi, h.stop_ramp_s};
    EXPECT_EQ(nsnt_fast_loop_check(&fast).status, NSNT_OK) << "the fast loop's stop ramp";
    EXPECT_FLOAT_EQ(h.pi.dt_s, 1.0f / static_cast<float>(NSNT_F28_FAST_RATE_HZ));
    EXPECT_NEAR(h.pwm.duty_at_zero + h.pwm.duty_per_V * h.pi.out_max_V, h.pwm.duty_max, 1e-6f)
        << "the PI limit is exactly the drive's largest duty";
    uint16_t prd = 0;
    ASSERT_EQ(nsnt_f28_pwm_period(NSNT_F28_SYSCLK_HZ, 20000u, &prd), NSNT_F28_OK);
    EXPECT_EQ(h.pwm_tbprd, prd);
    EXPECT_EQ(h.n_joints, nsnt_f28_robot_controller.model.n_trailers);
    EXPECT_GT(h.deadline.late_ticks, NSNT_F28_FAST_RATE_HZ / NSNT_F28_CONTROL_RATE_HZ);
    EXPECT_LT(h.deadline.task_budget_cycles, NSNT_F28_SYSCLK_HZ / NSNT_F28_CONTROL_RATE_HZ);
    EXPECT_GE(h.ssi.stale_ticks, h.n_joints) << "each encoder is read every n_joints ticks";
    EXPECT_LT((h.deadline.late_ticks + 1u) * (1000000u / NSNT_F28_FAST_RATE_HZ),
              nsnt_f28_watchdog_timeout_us(NSNT_F28_OSCCLK_HZ, NSNT_F28_WDPS))
        << "the missed-slot stop must latch (and the fast loop take the watchdog over) before it expires";
    EXPECT_EQ(h.cycles_per_us, 150u);
}

// --- The drives' fault line: GPIO12 = TZ1 trips both ePWMs ---

// Expected values from TI: GPIO12's 2-bit fields are bits 25:24 of GPAMUX1
// and GPAQSEL1 (DSP2833x_Gpio.h GPA1_BITS / GPAQSEL1 bits), mux 1 is TZ1
// (SPRS439 GPIO MUX table; C2000Ware InitTzGpio), qualification 11b is
// asynchronous, GPAPUD bit 12 = 0 enables the pull-up (SPRUFB0 GPIO);
// TZSEL OSHT1 is bit 8, TZCTL TZA = TZB = 10b (forced low) is 0x000A (SPRUG04).
TEST_F(HalF28335, StartUpWiresTheDrivesFaultLineToBothTripZones)
{
    ASSERT_EQ(boot(), 0u);
    EXPECT_EQ(nsnt_f28_gpio_ctrl_regs.GPAMUX1 & 0x03000000u, 0x01000000u) << "GPIO12 = TZ1";
    EXPECT_EQ(nsnt_f28_gpio_ctrl_regs.GPAQSEL1 & 0x03000000u, 0x03000000u) << "asynchronous";
    EXPECT_EQ(nsnt_f28_gpio_ctrl_regs.GPAPUD & 0x00001000u, 0u) << "pull-up on: the line is open drain";
    EXPECT_EQ(nsnt_f28_gpio_ctrl_regs.GPADIR & 0x00001000u, 0u) << "an input";
    for (volatile nsnt_f28_epwm_regs_t *pwm : {&nsnt_f28_epwm1_regs, &nsnt_f28_epwm2_regs}) {
        EXPECT_EQ(pwm->TZSEL, 0x0100u) << "one-shot trip from TZ1";
        EXPECT_EQ(pwm->TZCTL, 0x000Au) << "both outputs forced low";
        EXPECT_EQ(pwm->TZEINT, 0u);
    }
    EXPECT_EALLOW_BALANCED();
}

// Plays a drive pulling the fault line low: both one-shot trips latch.
static void drive_fault_line(bool low)
{
    if (low) {
        nsnt_f28_gpio_data_regs.GPADAT &= ~(1u << NSNT_F28_PIN_DRIVE_FAULT);
        nsnt_f28_epwm1_regs.TZFLG = NSNT_F28_TZ_OST | NSNT_F28_TZ_INT;
        nsnt_f28_epwm2_regs.TZFLG = NSNT_F28_TZ_OST | NSNT_F28_TZ_INT;
    } else {
        nsnt_f28_gpio_data_regs.GPADAT |= 1u << NSNT_F28_PIN_DRIVE_FAULT;
    }
}

TEST_F(HalF28335, ADriveFaultCutsAtOnceAndReArmClearsTheTripOnlyOnceTheLineIsHigh)
{
    ASSERT_EQ(boot(), 0u);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(5, 0.0f);
    ASSERT_EQ(g_nsnt_f28_hal.drives_enabled, 1);
    drive_fault_line(true);
    fast();
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 0) << "cut at the next fast tick";
    EXPECT_NE(g_nsnt_f28_hal.fast.latched_target & NSNT_TARGET_FAULT_DRIVE_FAULT, 0u);
    EXPECT_EQ(g_nsnt_f28_hal.fast.stopping, 0) << "no ramp: the hardware has forced the outputs low";
    // Re-arm while the drive still pulls the line low: the trip stays.
    nsnt_f28_epwm1_regs.TZCLR = 0u;
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_REARM), NSNT_CAN_OPERATOR_DONE);
    EXPECT_EQ(nsnt_f28_epwm1_regs.TZCLR, 0u) << "not cleared under an active line";
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(5, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 0) << "latched again";
    // The drive lets go: the next re-arm clears both trips and drives again.
    drive_fault_line(false);
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_REARM), NSNT_CAN_OPERATOR_DONE);
    for (volatile nsnt_f28_epwm_regs_t *pwm : {&nsnt_f28_epwm1_regs, &nsnt_f28_epwm2_regs}) {
        EXPECT_EQ(pwm->TZCLR, NSNT_F28_TZ_OST | NSNT_F28_TZ_INT) << "write 1 to clear OST and INT";
        pwm->TZFLG = static_cast<uint16_t>(pwm->TZFLG & ~pwm->TZCLR); // what the hardware does
    }
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(2, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 1);
    EXPECT_EQ(g_nsnt_f28_hal.fast.latched_target, 0u);
    EXPECT_EALLOW_BALANCED();
}

// --- Operator commands over eCAN, acted on in the control-task context ---

TEST_F(HalF28335, AfterBootTheDrivesStayCutUntilArmAndStart)
{
    ASSERT_EQ(boot(false), 0u);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(20, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 0) << "not armed";
    EXPECT_NE(g_nsnt_f28_hal.fast.latched_target & NSNT_TARGET_FAULT_NOT_ARMED, 0u);
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_START), NSNT_CAN_OPERATOR_REFUSED) << "start before arm";
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_ARM), NSNT_CAN_OPERATOR_DONE);
    run_ms(20, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 0) << "armed, not started";
    pc_deliver(0u, pc_command(++counter_, NSNT_CAN_COMMAND_START, 0u, 2500000u));
    EXPECT_EQ(nsnt_f28_hal_operator_step(nullptr), NSNT_CAN_OPERATOR_DONE);
    EXPECT_EQ(g_nsnt_f28_hal.op.trajectory_id, 0u);
    EXPECT_EQ(g_nsnt_f28_hal.op.start_at_us, 2500000u);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(2, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 1) << "started";
    EXPECT_EQ(g_nsnt_f28_hal.op.commands_refused, 1u);
}

TEST_F(HalF28335, EmergencyStopCutsAtTheNextFastTickAndLatches)
{
    ASSERT_EQ(boot(), 0u);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(5, 0.0f);
    ASSERT_EQ(g_nsnt_f28_hal.drives_enabled, 1);
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_EMERGENCY_STOP), NSNT_CAN_OPERATOR_DONE);
    fast();
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 0) << "cut at once, no ramp";
    EXPECT_EQ(nsnt_f28_epwm1_regs.AQCSFRC, NSNT_F28_AQCSFRC_CSFA_LOW);
    EXPECT_EQ(g_nsnt_f28_hal.fast.latched_target, NSNT_TARGET_FAULT_OPERATOR_ESTOP);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(50, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 0) << "latched: new setpoints do not drive";
    // The operator's re-arm releases it; the next setpoints drive again.
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_REARM), NSNT_CAN_OPERATOR_DONE);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(2, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 1);
    EXPECT_EQ(g_nsnt_f28_hal.fast.latched_target, 0u);
}

TEST_F(HalF28335, ControlledStopRampsThenCutsAndReArmDrivesAgain)
{
    ASSERT_EQ(boot(), 0u);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(5, 0.0f);
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_STOP), NSNT_CAN_OPERATOR_DONE);
    fast();
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 1) << "a ramp, not a cut";
    EXPECT_LT(g_nsnt_f28_hal.stop_factor, 1.0f);
    EXPECT_GT(g_nsnt_f28_hal.stop_factor, 0.0f);
    const int ramp_ms = static_cast<int>(std::lround(nsnt_f28_robot_hal.stop_ramp_s * 1000.0f));
    run_ms(ramp_ms + 5, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 0) << "cut at the ramp's end";
    EXPECT_EQ(g_nsnt_f28_hal.fast.latched_target, NSNT_TARGET_FAULT_OPERATOR_STOP);
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_REARM), NSNT_CAN_OPERATOR_DONE);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(2, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 1);
    EXPECT_FLOAT_EQ(g_nsnt_f28_hal.stop_factor, 1.0f);
}

TEST_F(HalF28335, ACorruptOrReplayedCommandChangesNothingAndIsCounted)
{
    ASSERT_EQ(boot(), 0u);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(5, 0.0f);
    nsnt_can_frame_t corrupt = pc_command(++counter_, NSNT_CAN_COMMAND_EMERGENCY_STOP);
    corrupt.data[1] ^= 0x01u;
    pc_deliver(0u, corrupt);
    EXPECT_EQ(nsnt_f28_hal_operator_step(nullptr), NSNT_CAN_OPERATOR_IDLE);
    // Replays: the very frame of an accepted arm, then an emergency stop on
    // that frame's counter.
    const nsnt_can_frame_t arm = pc_command(++counter_, NSNT_CAN_COMMAND_ARM);
    pc_deliver(0u, arm);
    EXPECT_EQ(nsnt_f28_hal_operator_step(nullptr), NSNT_CAN_OPERATOR_DONE);
    pc_deliver(0u, arm);
    EXPECT_EQ(nsnt_f28_hal_operator_step(nullptr), NSNT_CAN_OPERATOR_IDLE) << "the same frame again";
    pc_deliver(0u, pc_command(counter_, NSNT_CAN_COMMAND_EMERGENCY_STOP));
    EXPECT_EQ(nsnt_f28_hal_operator_step(nullptr), NSNT_CAN_OPERATOR_IDLE) << "a stop on a used counter";
    run_ms(5, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 1) << "still driving";
    EXPECT_EQ(g_nsnt_f28_hal.fast.latched_target, 0u);
    EXPECT_EQ(g_nsnt_f28_hal.link.refused[NSNT_CAN_LINK_REFUSED_CRC], 1u);
    EXPECT_EQ(g_nsnt_f28_hal.link.refused[NSNT_CAN_LINK_REFUSED_COUNTER_REPEAT], 2u);
    // ... and in the telemetry_rejects frame.
    nsnt_f28_ecana_regs.CANTRS = 0u;
    const nsnt_telemetry_t tm{};
    nsnt_hal_publish_telemetry(&tm);
    nsnt_can_values_t v{};
    ASSERT_EQ(pc_decode_mailbox(16u + 7u, v), NSNT_CAN_OK);
    ASSERT_EQ(v.message, NSNT_CAN_MSG_TELEMETRY_REJECTS);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_REJECTS_REJECTED_CRC], 1);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_REJECTS_REJECTED_COUNTER], 2);
}

TEST_F(HalF28335, HeartbeatLossWhileDrivingRampsToAStop)
{
    ASSERT_EQ(boot(), 0u);
    pc_deliver(0u, pc_frame(NSNT_CAN_MSG_HEARTBEAT_PC, ++counter_, {}));
    (void)nsnt_f28_hal_operator_step(nullptr);
    EXPECT_EQ(g_nsnt_f28_hal.op.pc_state, NSNT_CAN_LINK_PC_ALIVE);
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    int lost_at_ms = -1;
    for (int ms = 0; ms < 1000 && lost_at_ms < 0; ms += 10) {
        run_ms(10, 5.0f);
        (void)nsnt_f28_hal_operator_step(nullptr);
        if (g_nsnt_f28_hal.operator_faults & NSNT_TARGET_FAULT_LINK_LOST) {
            lost_at_ms = ms + 10;
        }
    }
    ASSERT_GT(lost_at_ms, 0) << "LINK_LOST raised";
    EXPECT_EQ(g_nsnt_f28_hal.op.pc_state, NSNT_CAN_LINK_PC_LOST);
    EXPECT_GE(static_cast<uint32_t>(lost_at_ms) * 1000u, NSNT_CAN_LINK_HEARTBEAT_TIMEOUT_US)
        << "not before the timeout";
    fast();
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 1) << "a ramp, not a cut";
    EXPECT_LT(g_nsnt_f28_hal.stop_factor, 1.0f);
    EXPECT_NE(g_nsnt_f28_hal.fast.latched_target & NSNT_TARGET_FAULT_LINK_LOST, 0u);
}

TEST_F(HalF28335, HeartbeatLossAtStandstillOnlyReports)
{
    ASSERT_EQ(boot(), 0u);
    pc_deliver(0u, pc_frame(NSNT_CAN_MSG_HEARTBEAT_PC, ++counter_, {}));
    for (int ms = 0; ms < 500; ms += 10) {
        run_ms(10, 0.0f);
        (void)nsnt_f28_hal_operator_step(nullptr);
    }
    EXPECT_EQ(g_nsnt_f28_hal.op.pc_state, NSNT_CAN_LINK_PC_LOST);
    EXPECT_EQ(g_nsnt_f28_hal.operator_faults, 0u);
}

TEST_F(HalF28335, AParameterWriteWithoutATaskIsRefusedAndCounted)
{
    ASSERT_EQ(boot(), 0u);
    const nsnt_can_link_parameter_t &p = nsnt_can_link_parameters[0];
    pc_deliver(0u, pc_frame(NSNT_CAN_MSG_PARAMETER_WRITE, ++counter_,
                            {{NSNT_CAN_SIG_PARAMETER_WRITE_PARAMETER_ID, p.id},
                             {NSNT_CAN_SIG_PARAMETER_WRITE_VALUE, p.min_micro}}));
    EXPECT_EQ(nsnt_f28_hal_operator_step(nullptr), NSNT_CAN_OPERATOR_REFUSED) << "nothing to apply it to";
    EXPECT_EQ(g_nsnt_f28_hal.op.parameters_refused, 1u);
    EXPECT_EQ(g_nsnt_f28_hal.op.parameters_applied, 0u);
}

// Start through the task: the hold stays until the period the task reaches
// start_at_us, and is released in that period's operator step.
TEST_F(HalF28335, StartReleasesTheDrivesAtThePeriodOfStartAtUs)
{
    ASSERT_EQ(boot(false), 0u);
    static nsnt_control_task_t task;
    ASSERT_EQ(nsnt_control_task_init(&task, &nsnt_f28_robot_controller).status, NSNT_OK);
    auto period = [&]() {
        run_ms(10, 0.0f);
        (void)nsnt_control_task_step(&task);
        return nsnt_f28_hal_operator_step(&task);
    };
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_ARM, &task), NSNT_CAN_OPERATOR_DONE);
    const uint32_t start_at_us = nsnt_hal_time_us() + 37000u; // 3.7 periods ahead
    pc_deliver(0u, pc_command(++counter_, NSNT_CAN_COMMAND_START, 0u, start_at_us));
    EXPECT_EQ(nsnt_f28_hal_operator_step(&task), NSNT_CAN_OPERATOR_DONE);
    int released_after = -1;
    for (int k = 1; k <= 6 && released_after < 0; ++k) {
        (void)period();
        if ((g_nsnt_f28_hal.operator_faults & NSNT_TARGET_FAULT_NOT_ARMED) == 0u) {
            released_after = k;
            EXPECT_GE(nsnt_hal_time_us(), start_at_us) << "not before start_at_us";
            EXPECT_EQ(task.telemetry.step, 0u) << "that period ran the reference at t = 0 (3 ms after it)";
        } else {
            EXPECT_LT(nsnt_hal_time_us(), start_at_us) << "held while start_at_us is ahead, period " << k;
            EXPECT_EQ(nsnt_control_task_started(&task), 0);
        }
    }
    EXPECT_EQ(released_after, 4) << "the first period at or after start_at_us";
    nsnt_hal_write_wheel_speeds(5.0f, 5.0f);
    run_ms(2, 0.0f);
    EXPECT_EQ(g_nsnt_f28_hal.drives_enabled, 1);
    EXPECT_EQ(g_nsnt_f28_hal.op.trajectory_id, 0u);
}

// A parameter write over eCAN reaches the task at standstill.
TEST_F(HalF28335, AParameterWriteAtStandstillTunesTheTask)
{
    ASSERT_EQ(boot(), 0u);
    static nsnt_control_task_t task;
    ASSERT_EQ(nsnt_control_task_init(&task, &nsnt_f28_robot_controller).status, NSNT_OK);
    ASSERT_EQ(task.cfg.outer.law, NSNT_LAW_SAMSON);
    const nsnt_can_link_parameter_t *xi = nsnt_can_link_parameter(2u);
    ASSERT_NE(xi, nullptr);
    ASSERT_EQ(xi->tunable, NSNT_TUNE_OUTER_XI);
    run_ms(10, 0.0f);
    pc_deliver(0u, pc_frame(NSNT_CAN_MSG_PARAMETER_WRITE, ++counter_,
                            {{NSNT_CAN_SIG_PARAMETER_WRITE_PARAMETER_ID, xi->id},
                             {NSNT_CAN_SIG_PARAMETER_WRITE_VALUE, 1500000}}));
    EXPECT_EQ(nsnt_f28_hal_operator_step(&task), NSNT_CAN_OPERATOR_DONE);
    EXPECT_FLOAT_EQ(task.cfg.outer.samson.xi, 1.5f);
    EXPECT_EQ(g_nsnt_f28_hal.op.parameters_applied, 1u);
    EXPECT_EQ(g_nsnt_f28_hal.op.parameters_refused, 0u);
}

// Re-arm through the task: refused while the camera is silent (nothing is
// released, the operator's stop stays latched), taken once it is live again.
TEST_F(HalF28335, ReArmIsRefusedWhileTheCameraIsSilent)
{
    ASSERT_EQ(boot(), 0u);
    static nsnt_control_task_t task;
    ASSERT_EQ(nsnt_control_task_init(&task, &nsnt_f28_robot_controller).status, NSNT_OK);
    ASSERT_EQ(nsnt_control_task_use_estimator(&task, &nsnt_f28_robot_estimator, NSNT_F28_ROBOT_STOP_RAMP_S).status,
              NSNT_OK);
    nsnt_f28_spia_regs.SPIFFRX = static_cast<uint16_t>(2u << NSNT_F28_SPIFFRX_RXFFST_SHIFT);
    nsnt_f28_spia_regs.SPIRXBUF = 0x1C4u;
    uint16_t camera_counter = 0u;
    auto camera = [&]() {
        ++camera_counter;
        pc_deliver(3u, pc_frame(NSNT_CAN_MSG_CAMERA_POSE, camera_counter,
                                {{NSNT_CAN_SIG_CAMERA_POSE_X, 0},
                                 {NSNT_CAN_SIG_CAMERA_POSE_Y, 0},
                                 {NSNT_CAN_SIG_CAMERA_POSE_HEADING, 0}}));
        pc_deliver(2u, pc_frame(NSNT_CAN_MSG_CAMERA_POSE_TIME, camera_counter,
                                {{NSNT_CAN_SIG_CAMERA_POSE_TIME_CAPTURE_TIME_US, nsnt_hal_time_us()}}));
    };
    auto period = [&]() {
        for (int i = 0; i < 10; ++i) {
            wheels_turn(0.0f);
            fast();
        }
        nsnt_f28_hal_control_begin(now_);
        (void)nsnt_control_task_step(&task);
        const nsnt_can_operator_result_t r = nsnt_f28_hal_operator_step(&task);
        nsnt_f28_hal_control_end(now_ + 50000u);
        return r;
    };
    for (int k = 0; k < 5; ++k) {
        camera();
        (void)period();
    }
    ASSERT_TRUE(nsnt_estimator_has_fix(&task.estimator)) << "the camera poses reached the estimator";
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_STOP, &task), NSNT_CAN_OPERATOR_DONE);
    const int silent_periods = static_cast<int>(nsnt_f28_robot_estimator.silence_timeout_s * 100.0f) + 20;
    for (int k = 0; k < silent_periods; ++k) {
        (void)period();
    }
    ASSERT_TRUE(nsnt_estimator_silent(&task.estimator, nsnt_hal_time_us()));
    const uint32_t refused = g_nsnt_f28_hal.op.commands_refused;
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_REARM, &task), NSNT_CAN_OPERATOR_REFUSED);
    EXPECT_EQ(g_nsnt_f28_hal.op.commands_refused, refused + 1u);
    EXPECT_NE(g_nsnt_f28_hal.fast.latched_target & NSNT_TARGET_FAULT_OPERATOR_STOP, 0u) << "nothing released";
    camera();
    (void)period();
    EXPECT_EQ(pc_operator(counter_, NSNT_CAN_COMMAND_REARM, &task), NSNT_CAN_OPERATOR_DONE);
    fast();
    EXPECT_EQ(g_nsnt_f28_hal.fast.latched_target, 0u);
}

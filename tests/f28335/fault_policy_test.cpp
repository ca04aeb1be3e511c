// fault_policy_test.cpp - the fault policy on the F28335 backend, on RAM
// register blocks: every row of the table through nsnt_f28_hal_fast_step,
// each target fault raised by its own path (an overlong control step, a
// stuck task, an overlong fast-loop run, a watchdog reset or a clock failure
// at start-up, an unused interrupt vector, the illegal-instruction trap, the
// operator's stops over eCAN, a lost PC heartbeat, no start since boot, a
// drive's fault line tripping the ePWMs), the outputs read back from the
// ePWM and GPIO registers, and the operator's re-arm over eCAN.
#include <cmath>

#include <gtest/gtest.h>

#include "nsnt_f28_board_fixture.hpp"
#include "nsnt_f28_test_support.hpp"
#include "fault_policy_rows.hpp"
#include "nsnt/f28335/board.h"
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

namespace {
void isr() {}
const nsnt_f28_isr_set_t kIsrs = {isr, isr, isr, isr, isr};
const uint32_t kFastCycles = 150000u;      // 1 ms at 150 MHz
const uint32_t kOnTimeStepCycles = 50000u; // a control step well within its budget

// The backend booted on RAM registers with the robot's configuration; the
// wheels stand (the eQEP counters never move); an on-time control
// step closes every tenth fast tick, as the 100 Hz task would.
class F28Backend : public nsnt_test::FastLoopBackend {
public:
    void reset() override
    {
        protect_reset();
        now_ = 0u;
        boot(true, false);
    }
    void write_setpoints(float r, float l) override
    {
        right_ = r;
        left_ = l;
        nsnt_hal_write_wheel_speeds(r, l);
    }
    void report_core(uint16_t bits) override { nsnt_hal_report_fault(bits); }
    void raise_target(uint16_t bit) override
    {
        switch (bit) {
        case NSNT_TARGET_FAULT_TASK_OVERRUN:
            nsnt_f28_hal_control_begin(now_);
            nsnt_f28_hal_control_end(now_ + 1200001u); // 8 ms + 1 cycle: over its budget
            break;
        case NSNT_TARGET_FAULT_TASK_MISSED:
            // The task stops completing: the fast loop finds out by itself.
            for (int i = 0; i < 100 && (g_nsnt_f28_hal.deadline.faults & bit) == 0u; ++i) {
                step(20000u, false);
            }
            break;
        case NSNT_TARGET_FAULT_FAST_OVERRUN:
            step(75001u, true); // half the 1 ms tick + 1 cycle
            break;
        case NSNT_TARGET_FAULT_WATCHDOG_RESET:
            boot(true, true);
            break;
        case NSNT_TARGET_FAULT_CLOCK:
            boot(false, false);
            break;
        case NSNT_TARGET_FAULT_UNEXPECTED_ISR:
            nsnt_f28_hal_unexpected_interrupt();
            break;
        case NSNT_TARGET_FAULT_ILLEGAL_INSTR:
            nsnt_f28_hal_illegal_trap();
            break;
        case NSNT_TARGET_FAULT_OPERATOR_ESTOP:
            (void)pc_operator(counter_, NSNT_CAN_COMMAND_EMERGENCY_STOP);
            break;
        case NSNT_TARGET_FAULT_OPERATOR_STOP:
            (void)pc_operator(counter_, NSNT_CAN_COMMAND_STOP);
            break;
        case NSNT_TARGET_FAULT_LINK_LOST:
            // A heartbeat, then the wheels turn while none follows.
            pc_deliver(g_nsnt_f28_hal.cfg.operator_mailbox, pc_frame(NSNT_CAN_MSG_HEARTBEAT_PC, ++counter_, {}));
            (void)nsnt_f28_hal_operator_step(nullptr);
            for (int i = 0; i < 400 && (g_nsnt_f28_hal.operator_faults & bit) == 0u; ++i) {
                nsnt_f28_eqep1_regs.QPOSCNT = nsnt_f28_eqep1_regs.QPOSCNT + 100u;
                nsnt_f28_eqep2_regs.QPOSCNT = nsnt_f28_eqep2_regs.QPOSCNT - 100u;
                step(20000u, true);
                if (g_nsnt_f28_hal.fast_ticks % 10u == 0u) {
                    (void)nsnt_f28_hal_operator_step(nullptr);
                }
            }
            break;
        case NSNT_TARGET_FAULT_NOT_ARMED:
            boot(true, false, false);
            break;
        case NSNT_TARGET_FAULT_DRIVE_FAULT:
            // A drive pulls the fault line (TZ1) low: the ePWMs' one-shot
            // trips latch in hardware, played here on the RAM registers.
            nsnt_f28_gpio_data_regs.GPADAT &= ~(1u << NSNT_F28_PIN_DRIVE_FAULT);
            nsnt_f28_epwm1_regs.TZFLG = static_cast<uint16_t>(NSNT_F28_TZ_OST | NSNT_F28_TZ_INT);
            nsnt_f28_epwm2_regs.TZFLG = static_cast<uint16_t>(NSNT_F28_TZ_OST | NSNT_F28_TZ_INT);
            break;
        default:
            ADD_FAILURE() << "no path raises target fault 0x" << std::hex << bit;
        }
        const uint16_t tripped = nsnt_f28_pwm_tripped(&nsnt_f28_epwm1_regs) ? NSNT_F28_FAULT_DRIVE : 0u;
        EXPECT_NE((g_nsnt_f28_hal.deadline.faults | g_nsnt_f28_hal.operator_faults | tripped) & bit, 0u)
            << "raised through the backend's path";
    }
    nsnt_fast_loop_out_t tick() override
    {
        step(20000u, true);
        nsnt_fast_loop_out_t o{};
        o.voltage_right_V = g_nsnt_f28_hal.voltage_right_V;
        o.voltage_left_V = g_nsnt_f28_hal.voltage_left_V;
        o.drives_enabled = g_nsnt_f28_hal.drives_enabled;
        o.stop_factor = g_nsnt_f28_hal.stop_factor;
        // The registers say the same as the backend's state.
        const bool enable_set = (nsnt_f28_gpio_data_regs.GPASET & (1u << NSNT_F28_PIN_DRIVE_EN)) != 0u;
        const bool enable_cleared = (nsnt_f28_gpio_data_regs.GPACLEAR & (1u << NSNT_F28_PIN_DRIVE_EN)) != 0u;
        EXPECT_EQ(enable_set, o.drives_enabled != 0);
        EXPECT_EQ(enable_cleared, o.drives_enabled == 0);
        if (o.drives_enabled == 0) {
            EXPECT_EQ(nsnt_f28_epwm1_regs.AQCSFRC, NSNT_F28_AQCSFRC_CSFA_LOW);
            EXPECT_EQ(nsnt_f28_epwm2_regs.AQCSFRC, NSNT_F28_AQCSFRC_CSFA_LOW);
        }
        return o;
    }
    // The operator's re-arm over eCAN; after a boot, arm and start too.
    void rearm() override
    {
        // A tripped drive has recovered: it lets its fault line go high.
        nsnt_f28_gpio_data_regs.GPADAT |= 1u << NSNT_F28_PIN_DRIVE_FAULT;
        (void)pc_operator(counter_, NSNT_CAN_COMMAND_REARM);
        trip_clear_takes_effect(nsnt_f28_epwm1_regs);
        trip_clear_takes_effect(nsnt_f28_epwm2_regs);
        if ((g_nsnt_f28_hal.operator_faults & NSNT_TARGET_FAULT_NOT_ARMED) != 0u) {
            (void)pc_operator(counter_, NSNT_CAN_COMMAND_ARM);
            (void)pc_operator(counter_, NSNT_CAN_COMMAND_START);
        }
    }
    float dt_s() const override { return nsnt_f28_robot_hal.pi.dt_s; }
    float stop_ramp_s() const override { return nsnt_f28_robot_hal.stop_ramp_s; }

private:
    // Plays TZCLR's write-1-to-clear on a RAM register block.
    static void trip_clear_takes_effect(volatile nsnt_f28_epwm_regs_t &pwm)
    {
        pwm.TZFLG = static_cast<uint16_t>(pwm.TZFLG & ~pwm.TZCLR);
        pwm.TZCLR = 0u;
    }

    // A device reset (every register back to its test power-on state), then
    // the start-up, and the operator's arm and start when started.
    void boot(bool clock_locks, bool after_watchdog_reset, bool started = true)
    {
        clear_all_registers();
        nsnt_f28_poll_hook = clock_locks ? hardware : nullptr;
        nsnt_f28_sysctrl_regs.WDCR = after_watchdog_reset ? NSNT_F28_WDCR_WDFLAG : 0u;
        nsnt_f28_cpu_timer2_regs.TIM = ~now_;
        (void)nsnt_f28_board_init(&nsnt_f28_robot_hal, &kIsrs, NSNT_CAN_ID_CAMERA_POSE, NSNT_CAN_ID_OPERATOR_COMMAND);
        nsnt_f28_poll_hook = hardware;
        if (started) {
            (void)pc_operator(counter_, NSNT_CAN_COMMAND_ARM);
            (void)pc_operator(counter_, NSNT_CAN_COMMAND_START); // refused after a start-up fault
        }
        nsnt_hal_write_wheel_speeds(right_, left_);
    }

    // One fast tick of run_cycles; with control, every tenth closes an on-time step.
    void step(uint32_t run_cycles, bool control)
    {
        now_ += kFastCycles;
        nsnt_f28_cpu_timer2_regs.TIM = ~now_;
        nsnt_f28_gpio_data_regs.GPASET = 0u; // RAM keeps the last write: clear to see this tick's
        nsnt_f28_gpio_data_regs.GPACLEAR = 0u;
        nsnt_f28_hal_fast_step(now_);
        nsnt_f28_hal_fast_done(now_ + run_cycles);
        if (control && g_nsnt_f28_hal.fast_ticks % 10u == 0u) {
            nsnt_f28_hal_control_begin(now_);
            nsnt_f28_hal_control_end(now_ + kOnTimeStepCycles);
        }
    }

    uint32_t now_ = 0u;
    uint16_t counter_ = 0u; // the PC's command counter
    float right_ = 0.0f, left_ = 0.0f;
};
} // namespace

TEST(F28FaultPolicy, EveryRowOnTheTargetBackend)
{
    F28Backend b;
    nsnt_test::check_every_row(b);
    EXPECT_EQ(nsnt_f28_host_protect.critical_depth, 0);
}

TEST(F28FaultPolicy, TheStatusFrameShowsALatchedCoreFault)
{
    F28Backend b;
    b.reset();
    b.write_setpoints(5.0f, 5.0f);
    nsnt_telemetry_t tm{};
    tm.step = 7u;
    tm.faults = NSNT_FAULT_NONFINITE_CMD;
    nsnt_hal_report_fault(tm.faults);
    (void)b.tick();
    nsnt_f28_ecana_regs.CANTRS = 0u; // earlier frames went out (RAM does not clear it)
    nsnt_hal_publish_telemetry(&tm);
    nsnt_can_values_t v{};
    ASSERT_EQ(pc_decode_mailbox(16u + NSNT_F28_TX_TELEMETRY, v), NSNT_CAN_OK);
    EXPECT_EQ(v.message, NSNT_CAN_MSG_TELEMETRY_STATUS);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_STATUS_FAULTS], NSNT_FAULT_NONFINITE_CMD) << "this period's";
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_STATUS_TARGET_FAULTS], NSNT_F28_FAULT_CORE) << "a core fault holds a stop";
    // A sensor fault is reported but holds nothing.
    b.rearm();
    tm.faults = NSNT_FAULT_SENSOR;
    nsnt_hal_report_fault(tm.faults);
    (void)b.tick();
    nsnt_f28_ecana_regs.CANTRS = 0u;
    nsnt_hal_publish_telemetry(&tm);
    ASSERT_EQ(pc_decode_mailbox(16u + NSNT_F28_TX_TELEMETRY, v), NSNT_CAN_OK);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_STATUS_FAULTS], NSNT_FAULT_SENSOR);
    EXPECT_EQ(v.raw[NSNT_CAN_SIG_TELEMETRY_STATUS_TARGET_FAULTS], 0);
}

// nsnt_f28_board_fixture.hpp - what the end-to-end tests of the F28335 backend
// share: every RAM register block back to zero (a device reset of the test),
// and the hardware the start-up waits on.
#pragma once

#include "nsnt_f28_test_support.hpp"
#include "nsnt/f28335/regs/cpu_timer_regs.h"
#include "nsnt/f28335/regs/ecan_regs.h"
#include "nsnt/f28335/regs/epwm_regs.h"
#include "nsnt/f28335/regs/eqep_regs.h"
#include "nsnt/f28335/regs/gpio_regs.h"
#include "nsnt/f28335/regs/pie_regs.h"
#include "nsnt/f28335/regs/spi_regs.h"
#include "nsnt/f28335/regs/sysctrl_regs.h"

// Plays the hardware the start-up waits on: PLL lock, CAN CCE after CCR.
inline void hardware()
{
    if (nsnt_f28_sysctrl_regs.PLLCR != 0u) {
        nsnt_f28_sysctrl_regs.PLLSTS = static_cast<uint16_t>(nsnt_f28_sysctrl_regs.PLLSTS | NSNT_F28_PLLSTS_PLLLOCKS);
    }
    if (nsnt_f28_ecana_regs.CANMC & NSNT_F28_CANMC_CCR) {
        nsnt_f28_ecana_regs.CANES = nsnt_f28_ecana_regs.CANES | NSNT_F28_CANES_CCE;
    } else {
        nsnt_f28_ecana_regs.CANES = nsnt_f28_ecana_regs.CANES & ~NSNT_F28_CANES_CCE;
    }
}

// Zeroes every register block the backend uses.
inline void clear_all_registers()
{
    ram_clear(nsnt_f28_cpu_timer0_regs);
    ram_clear(nsnt_f28_cpu_timer1_regs);
    ram_clear(nsnt_f28_cpu_timer2_regs);
    ram_clear(nsnt_f28_pie_ctrl_regs);
    ram_clear(nsnt_f28_pie_vect_table);
    ram_clear(nsnt_f28_sysctrl_regs);
    ram_clear(nsnt_f28_gpio_ctrl_regs);
    ram_clear(nsnt_f28_gpio_data_regs);
    ram_clear(nsnt_f28_epwm1_regs);
    ram_clear(nsnt_f28_epwm2_regs);
    ram_clear(nsnt_f28_eqep1_regs);
    ram_clear(nsnt_f28_eqep2_regs);
    ram_clear(nsnt_f28_spia_regs);
    ram_clear(nsnt_f28_ecana_regs);
    ram_clear(nsnt_f28_ecana_lam_regs);
    ram_clear(nsnt_f28_ecana_mboxes);
}

// --- The PC's side of the link, on the eCAN registers ---------------------

#include <initializer_list>
#include <utility>

#include <gtest/gtest.h>

#include "../can/pc_frame.hpp"
#include "nsnt/can/codec.h"
#include "nsnt/f28335/ecan.h"
#include "nsnt/f28335/hal_f28335.h"

// A PC frame of message mi with counter and raw signal values (tests/can/pc_frame.hpp).
inline nsnt_can_frame_t pc_frame(uint16_t mi, uint16_t counter,
                                 std::initializer_list<std::pair<uint16_t, int64_t>> raws)
{
    return frame(mi, counter, raws);
}

inline nsnt_can_frame_t pc_command(uint16_t counter, uint16_t command, uint16_t trajectory = 0u, uint32_t start_us = 0u)
{
    return pc_frame(NSNT_CAN_MSG_OPERATOR_COMMAND, counter,
                    {{NSNT_CAN_SIG_OPERATOR_COMMAND_COMMAND, command},
                     {NSNT_CAN_SIG_OPERATOR_COMMAND_TRAJECTORY_ID, trajectory},
                     {NSNT_CAN_SIG_OPERATOR_COMMAND_START_AT_US, start_us}});
}

inline uint32_t g_pc_rmp_bits = 0u; // what the next pending check shows, once
inline void pc_rmp_once()
{
    nsnt_f28_ecana_regs.CANRMP = g_pc_rmp_bits;
    g_pc_rmp_bits = 0u;
}

// Puts frame f into receive mailbox mb as the eCAN module would, and runs
// the receive interrupt's body over it (the bit shows pending once).
inline void pc_deliver(uint16_t mb, const nsnt_can_frame_t &f)
{
    nsnt_f28_can_frame_t hw{};
    hw.id = f.id;
    hw.dlc = f.dlc;
    for (uint16_t i = 0; i < NSNT_F28_CAN_MAX_DLC; ++i) {
        hw.data[i] = f.data[i];
    }
    uint32_t mdl = 0u, mdh = 0u;
    nsnt_f28_can_pack(&hw, &mdl, &mdh);
    auto &m = nsnt_f28_ecana_mboxes.mbox[mb];
    m.MSGID = f.id << 18;
    m.MSGCTRL = f.dlc;
    m.MDL = mdl;
    m.MDH = mdh;
    const nsnt_f28_poll_hook_t saved = nsnt_f28_poll_hook;
    g_pc_rmp_bits = 1uL << mb;
    nsnt_f28_poll_hook = pc_rmp_once;
    nsnt_f28_hal_can_rx();
    nsnt_f28_poll_hook = saved;
}

// The operator's command over eCAN (the first operator mailbox), acted on by
// the next operator step of the control-task context.
inline nsnt_can_operator_result_t pc_operator(uint16_t &counter, uint16_t command, nsnt_control_task_t *task = nullptr)
{
    pc_deliver(g_nsnt_f28_hal.cfg.operator_mailbox, pc_command(++counter, command));
    return nsnt_f28_hal_operator_step(task);
}

// Arm, then start: what the operator sends after boot to release the drives.
inline void pc_arm_and_start(uint16_t &counter)
{
    EXPECT_EQ(pc_operator(counter, NSNT_CAN_COMMAND_ARM), NSNT_CAN_OPERATOR_DONE);
    EXPECT_EQ(pc_operator(counter, NSNT_CAN_COMMAND_START), NSNT_CAN_OPERATOR_DONE);
}

// Decodes the frame waiting in transmit mailbox mb with the codec (its
// identifier as start-up set it). Returns the codec's error.
inline nsnt_can_error_t pc_decode_mailbox(uint16_t mb, nsnt_can_values_t &v)
{
    const auto &m = nsnt_f28_ecana_mboxes.mbox[mb];
    nsnt_f28_can_frame_t hw{};
    nsnt_f28_can_unpack(m.MDL, m.MDH, &hw);
    nsnt_can_frame_t f{};
    f.id = (m.MSGID >> 18) & 0x7FFu;
    f.dlc = static_cast<uint16_t>(m.MSGCTRL & 0xFu);
    for (uint16_t i = 0; i < NSNT_CAN_MAX_DLC; ++i) {
        f.data[i] = hw.data[i];
    }
    v = nsnt_can_values_t{};
    return nsnt_can_decode(&f, nullptr, &v).error;
}

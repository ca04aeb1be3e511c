// Every register the drivers use, at TI's absolute word address, and every
// bit or field they use, at TI's position. The expected values are written
// here from TI's documents, never from this project's headers:
//  - frame origins: SPRS439 (F28335 datasheet) "Peripheral Frame" tables,
//    the same origins as C2000Ware device_support/f2833x/headers/cmd/
//    DSP2833x_Headers_nonBIOS.cmd (lines 65-119, cited per frame below);
//  - register addresses: the register tables of SPRS439 and of each TRM,
//    cross-checked with the register order of C2000Ware's
//    device_support/f2833x/headers/include/DSP2833x_*.h (file:line below);
//  - bit positions: the TRM register figures, cross-checked with the same
//    headers' bit-field structs.
// A register's address is frame origin + offsetof() / 2: on the host a
// uint16_t is 2 bytes (one C28x word) and a uint32_t aligns to 4 bytes (two
// words, as the C28x aligns 32-bit registers to even words).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "nsnt/f28335/regs/cpu_timer_regs.h"
#include "nsnt/f28335/regs/ecan_regs.h"
#include "nsnt/f28335/regs/epwm_regs.h"
#include "nsnt/f28335/regs/eqep_regs.h"
#include "nsnt/f28335/regs/flash_regs.h"
#include "nsnt/f28335/regs/gpio_regs.h"
#include "nsnt/f28335/regs/pie_regs.h"
#include "nsnt/f28335/regs/spi_regs.h"
#include "nsnt/f28335/regs/sysctrl_regs.h"

// Word address of member in a block whose frame starts at base.
#define AT(base, type, member) ((base) + static_cast<uint32_t>(offsetof(type, member) / 2u))
// Words a block occupies.
#define WORDS(type) static_cast<uint32_t>(sizeof(type) / 2u)

namespace {
constexpr uint32_t bit(unsigned n)
{
    return uint32_t{1} << n;
}
// Mask of bits hi..lo.
constexpr uint32_t field(unsigned hi, unsigned lo)
{
    return ((uint32_t{1} << (hi - lo + 1u)) - 1u) << lo;
}

// Frame origins (word addresses) from SPRS439, "Peripheral Frame 0/1/2
// Registers", and DSP2833x_Headers_nonBIOS.cmd (line of its MEMORY entry).
constexpr uint32_t kFlashRegs = 0x0A80u; // FLASH_REGS, cmd:66
constexpr uint32_t kCpuTimer0 = 0x0C00u; // CPU_TIMER0, cmd:73
constexpr uint32_t kCpuTimer1 = 0x0C08u; // CPU_TIMER1, cmd:74
constexpr uint32_t kCpuTimer2 = 0x0C10u; // CPU_TIMER2, cmd:75
constexpr uint32_t kPieCtrl = 0x0CE0u;   // PIE_CTRL, cmd:77
constexpr uint32_t kPieVect = 0x0D00u;   // PIE_VECT, cmd:78 (0x100 words)
constexpr uint32_t kEcanA = 0x6000u;     // ECANA, cmd:85
constexpr uint32_t kEcanALam = 0x6040u;  // ECANA_LAM, cmd:86
constexpr uint32_t kEcanAMots = 0x6080u; // ECANA_MOTS, cmd:87: the next frame after the LAMs
constexpr uint32_t kEcanAMbox = 0x6100u; // ECANA_MBOX, cmd:89 (0x100 words)
constexpr uint32_t kEpwm1 = 0x6800u;     // EPWM1, cmd:97
constexpr uint32_t kEpwm2 = 0x6840u;     // EPWM2, cmd:98
constexpr uint32_t kEpwm3 = 0x6880u;     // EPWM3, cmd:99
constexpr uint32_t kEqep1 = 0x6B00u;     // EQEP1, cmd:111
constexpr uint32_t kEqep2 = 0x6B40u;     // EQEP2, cmd:112
constexpr uint32_t kGpioCtrl = 0x6F80u;  // GPIOCTRL, cmd:114
constexpr uint32_t kGpioData = 0x6FC0u;  // GPIODAT, cmd:115
constexpr uint32_t kGpioInt = 0x6FE0u;   // GPIOINT, cmd:116: the next frame after the data block
constexpr uint32_t kSysCtrl = 0x7010u;   // SYSTEM, cmd:118
constexpr uint32_t kSpiA = 0x7040u;      // SPIA, cmd:119
constexpr uint32_t kSciA = 0x7050u;      // SCIA, cmd:120: the next frame after SPI-A
constexpr uint32_t kWordsPerVector = 2u; // SPRUFB0 "PIE Vector Table": 32-bit vectors
} // namespace

// SPRS439 "CPU-Timers 0, 1, 2 Configuration and Control Registers";
// DSP2833x_CpuTimers.h:140-147 (TIM, PRD, TCR, reserved, TPR, TPRH).
TEST(RegsLayout, CpuTimerAddresses)
{
    using T = nsnt_f28_cpu_timer_regs_t;
    EXPECT_EQ(AT(kCpuTimer0, T, TIM), 0x0C00u); // TIMER0TIM (TIMH at 0x0C01)
    EXPECT_EQ(AT(kCpuTimer0, T, PRD), 0x0C02u); // TIMER0PRD
    EXPECT_EQ(AT(kCpuTimer0, T, TCR), 0x0C04u); // TIMER0TCR
    EXPECT_EQ(AT(kCpuTimer0, T, TPR), 0x0C06u); // TIMER0TPR
    EXPECT_EQ(AT(kCpuTimer0, T, TPRH), 0x0C07u);
    EXPECT_EQ(AT(kCpuTimer1, T, TIM), 0x0C08u);
    EXPECT_EQ(AT(kCpuTimer1, T, TCR), 0x0C0Cu);
    EXPECT_EQ(AT(kCpuTimer2, T, TIM), 0x0C10u);
    EXPECT_EQ(AT(kCpuTimer2, T, TPRH), 0x0C17u);
    EXPECT_LE(kCpuTimer0 + WORDS(T), kCpuTimer1) << "timer 0 would run into timer 1";
}

// SPRUFB0 "TIMERxTCR" figure; DSP2833x_CpuTimers.h:68-78.
TEST(RegsLayout, CpuTimerBits)
{
    EXPECT_EQ(NSNT_F28_TCR_TSS, bit(4));
    EXPECT_EQ(NSNT_F28_TCR_TRB, bit(5));
    EXPECT_EQ(NSNT_F28_TCR_SOFT, bit(10));
    EXPECT_EQ(NSNT_F28_TCR_FREE, bit(11));
    EXPECT_EQ(NSNT_F28_TCR_TIE, bit(14));
    EXPECT_EQ(NSNT_F28_TCR_TIF, bit(15));
}

// SPRS439 "PIE Configuration and Control Registers"; DSP2833x_PieCtrl.h:136-163.
// Vector addresses: SPRUFB0 "PIE Vector Table"; the order of
// DSP2833x_PieVect.h (XINT13 line 86, TINT0 line 115, ECAN0INTA line 209).
TEST(RegsLayout, PieAddresses)
{
    using T = nsnt_f28_pie_ctrl_regs_t;
    EXPECT_EQ(AT(kPieCtrl, T, PIECTRL), 0x0CE0u);
    EXPECT_EQ(AT(kPieCtrl, T, PIEACK), 0x0CE1u);
    EXPECT_EQ(AT(kPieCtrl, T, group[0].IER), 0x0CE2u);  // PIEIER1
    EXPECT_EQ(AT(kPieCtrl, T, group[0].IFR), 0x0CE3u);  // PIEIFR1
    EXPECT_EQ(AT(kPieCtrl, T, group[8].IER), 0x0CF2u);  // PIEIER9
    EXPECT_EQ(AT(kPieCtrl, T, group[8].IFR), 0x0CF3u);  // PIEIFR9
    EXPECT_EQ(AT(kPieCtrl, T, group[11].IER), 0x0CF8u); // PIEIER12
    EXPECT_EQ(AT(kPieCtrl, T, group[11].IFR), 0x0CF9u); // PIEIFR12
    // A vector is a 32-bit code address on the C28x (2 words); a host pointer
    // is wider, so the vector's address is computed from its index.
    EXPECT_EQ(kPieVect + kWordsPerVector * NSNT_F28_VEC_TINT1, 0x0D1Au);     // INT13 (CPU timer 1)
    EXPECT_EQ(kPieVect + kWordsPerVector * NSNT_F28_VEC_TINT0, 0x0D4Cu);     // INT1.7 TINT0
    EXPECT_EQ(kPieVect + kWordsPerVector * NSNT_F28_VEC_ECAN0INTA, 0x0DC8u); // INT9.5 ECAN0INTA
    EXPECT_EQ(kPieVect + kWordsPerVector * NSNT_F28_PIE_VECTOR_INDEX(12u, 8u), 0x0DFEu);
    EXPECT_EQ(kPieVect + kWordsPerVector * NSNT_F28_PIE_VECTORS, 0x0E00u) << "the vector table is 0x0D00..0x0DFF";
}

// SPRUFB0 "PIECTRL", "PIEACK" figures; DSP2833x_PieCtrl.h:59-62, 112-124.
// CPU IER bits: INTn is bit n-1 (C28x CPU reference SPRU430, "IER").
TEST(RegsLayout, PieBits)
{
    EXPECT_EQ(NSNT_F28_PIECTRL_ENPIE, bit(0));
    EXPECT_EQ(NSNT_F28_PIE_GROUPS, 12u); // PIEACK ACK1..ACK12 in bits 11:0
    EXPECT_EQ(NSNT_F28_CPU_INT_BIT(1u), bit(0));
    EXPECT_EQ(NSNT_F28_CPU_INT_BIT(9u), bit(8));
    EXPECT_EQ(NSNT_F28_CPU_INT_BIT(13u), bit(12));
}

// SPRS439 "PLL, Clocking, Watchdog, and Low-Power Mode Registers";
// DSP2833x_SysCtrl.h:216-255 (word 0 reserved, PLLSTS word 1, ...).
TEST(RegsLayout, SysCtrlAddresses)
{
    using T = nsnt_f28_sysctrl_regs_t;
    EXPECT_EQ(AT(kSysCtrl, T, PLLSTS), 0x7011u);
    EXPECT_EQ(AT(kSysCtrl, T, HISPCP), 0x701Au);
    EXPECT_EQ(AT(kSysCtrl, T, LOSPCP), 0x701Bu);
    EXPECT_EQ(AT(kSysCtrl, T, PCLKCR0), 0x701Cu);
    EXPECT_EQ(AT(kSysCtrl, T, PCLKCR1), 0x701Du);
    EXPECT_EQ(AT(kSysCtrl, T, LPMCR0), 0x701Eu);
    EXPECT_EQ(AT(kSysCtrl, T, PCLKCR3), 0x7020u);
    EXPECT_EQ(AT(kSysCtrl, T, PLLCR), 0x7021u);
    EXPECT_EQ(AT(kSysCtrl, T, SCSR), 0x7022u);
    EXPECT_EQ(AT(kSysCtrl, T, WDCNTR), 0x7023u);
    EXPECT_EQ(AT(kSysCtrl, T, WDKEY), 0x7025u);
    EXPECT_EQ(AT(kSysCtrl, T, WDCR), 0x7029u);
    EXPECT_LE(kSysCtrl + WORDS(T), 0x7030u) << "SYSTEM frame is 0x20 words (cmd:118)";
}

// SPRUFB0 "PLLSTS", "PLLCR", "LOSPCP", "PCLKCR0/1/3" figures;
// DSP2833x_SysCtrl.h:59-68, 92-95, 105-119, 130-145, 156-164, 175-177.
TEST(RegsLayout, ClockBits)
{
    EXPECT_EQ(NSNT_F28_PLLSTS_PLLLOCKS, bit(0));
    EXPECT_EQ(NSNT_F28_PLLSTS_PLLOFF, bit(2));
    EXPECT_EQ(NSNT_F28_PLLSTS_MCLKSTS, bit(3));
    EXPECT_EQ(NSNT_F28_PLLSTS_MCLKCLR, bit(4));
    EXPECT_EQ(NSNT_F28_PLLSTS_OSCOFF, bit(5));
    EXPECT_EQ(NSNT_F28_PLLSTS_MCLKOFF, bit(6));
    EXPECT_EQ(NSNT_F28_PLLSTS_DIVSEL_MASK, field(8, 7));
    EXPECT_EQ(NSNT_F28_PLLSTS_DIVSEL_SHIFT, 7u);
    EXPECT_EQ(NSNT_F28_PLLSTS_DIVSEL_BY2, 2u); // SPRUFB0: DIVSEL 10b = /2, 0x = /4
    EXPECT_EQ(NSNT_F28_PLLCR_DIV_MASK, field(3, 0));
    EXPECT_EQ(NSNT_F28_LOSPCP_MASK, field(2, 0));
    EXPECT_EQ(NSNT_F28_PCLKCR0_TBCLKSYNC, bit(2));
    EXPECT_EQ(NSNT_F28_PCLKCR0_SPIAENCLK, bit(8));
    EXPECT_EQ(NSNT_F28_PCLKCR0_ECANAENCLK, bit(14));
    EXPECT_EQ(NSNT_F28_PCLKCR1_EPWM1ENCLK, bit(0));
    EXPECT_EQ(NSNT_F28_PCLKCR1_EPWM2ENCLK, bit(1));
    EXPECT_EQ(NSNT_F28_PCLKCR1_EQEP1ENCLK, bit(14));
    EXPECT_EQ(NSNT_F28_PCLKCR1_EQEP2ENCLK, bit(15));
    EXPECT_EQ(NSNT_F28_PCLKCR3_CPUTIMER0ENCLK, bit(8));
    EXPECT_EQ(NSNT_F28_PCLKCR3_CPUTIMER1ENCLK, bit(9));
    EXPECT_EQ(NSNT_F28_PCLKCR3_CPUTIMER2ENCLK, bit(10));
    EXPECT_EQ(NSNT_F28_PCLKCR3_GPIOINENCLK, bit(13));
}

// SPRUFB0 "SCSR", "WDCR", "WDKEY" figures (TI's header defines no bits for
// these); cross-checks: C2000Ware DSP2833x_SysCtrl.c disables the watchdog
// with WDCR = 0x0068 (line 185) and services it with WDKEY 0x55, 0xAA
// (lines 173-174).
TEST(RegsLayout, WatchdogBits)
{
    EXPECT_EQ(NSNT_F28_SCSR_WDOVERRIDE, bit(0));
    EXPECT_EQ(NSNT_F28_SCSR_WDENINT, bit(1));
    EXPECT_EQ(NSNT_F28_WDCR_WDPS_MASK, field(2, 0));
    EXPECT_EQ(NSNT_F28_WDCR_WDCHK, 5u << 3) << "WDCHK 5:3 = 101b";
    EXPECT_EQ(NSNT_F28_WDCR_WDDIS, bit(6));
    EXPECT_EQ(NSNT_F28_WDCR_WDFLAG, bit(7));
    EXPECT_EQ(NSNT_F28_WDCR_WDCHK | NSNT_F28_WDCR_WDDIS, 0x0068u);
    EXPECT_EQ(NSNT_F28_WDKEY_ENABLE_RESET, 0x55u);
    EXPECT_EQ(NSNT_F28_WDKEY_RESET, 0xAAu);
}

// SPRS439 "Flash/OTP Configuration Registers"; DSP2833x_SysCtrl.h:447-465
// (layout), 324-326 (FOPT), 376-382 (STDBYWAIT 8:0), 416-420 (FBANKWAIT),
// 434-436 (FOTPWAIT). Values at 150 MHz: SPRS439 flash wait-state table,
// C2000Ware DSP2833x_SysCtrl.c InitFlash (lines 109-155).
TEST(RegsLayout, Flash)
{
    using T = nsnt_f28_flash_regs_t;
    EXPECT_EQ(AT(kFlashRegs, T, FOPT), 0x0A80u);
    EXPECT_EQ(AT(kFlashRegs, T, FPWR), 0x0A82u);
    EXPECT_EQ(AT(kFlashRegs, T, FSTATUS), 0x0A83u);
    EXPECT_EQ(AT(kFlashRegs, T, FSTDBYWAIT), 0x0A84u);
    EXPECT_EQ(AT(kFlashRegs, T, FACTIVEWAIT), 0x0A85u);
    EXPECT_EQ(AT(kFlashRegs, T, FBANKWAIT), 0x0A86u);
    EXPECT_EQ(AT(kFlashRegs, T, FOTPWAIT), 0x0A87u);
    EXPECT_EQ(NSNT_F28_FOPT_ENPIPE, bit(0));
    EXPECT_EQ(NSNT_F28_FBANKWAIT_150MHZ, (5u << 8) | 5u) << "PAGEWAIT 11:8 = 5, RANDWAIT 3:0 = 5";
    EXPECT_EQ(NSNT_F28_FOTPWAIT_150MHZ, 8u);
    EXPECT_EQ(NSNT_F28_FLASH_STANDBY_WAIT, field(8, 0));
}

// SPRS439 "GPIO Registers"; DSP2833x_Gpio.h:352-413 (control: GPAPUD then
// one 32-bit reserved, GPBPUD then 8 reserved words), 415-462 (data).
TEST(RegsLayout, GpioAddresses)
{
    using C = nsnt_f28_gpio_ctrl_regs_t;
    EXPECT_EQ(AT(kGpioCtrl, C, GPACTRL), 0x6F80u);
    EXPECT_EQ(AT(kGpioCtrl, C, GPAQSEL1), 0x6F82u); // SPRS439 Table 8-17
    EXPECT_EQ(AT(kGpioCtrl, C, GPAMUX1), 0x6F86u);
    EXPECT_EQ(AT(kGpioCtrl, C, GPAMUX2), 0x6F88u);
    EXPECT_EQ(AT(kGpioCtrl, C, GPADIR), 0x6F8Au);
    EXPECT_EQ(AT(kGpioCtrl, C, GPAPUD), 0x6F8Cu);
    EXPECT_EQ(AT(kGpioCtrl, C, GPBCTRL), 0x6F90u);
    EXPECT_EQ(AT(kGpioCtrl, C, GPBMUX1), 0x6F96u);
    EXPECT_EQ(AT(kGpioCtrl, C, GPBMUX2), 0x6F98u);
    EXPECT_EQ(AT(kGpioCtrl, C, GPBDIR), 0x6F9Au);
    EXPECT_EQ(AT(kGpioCtrl, C, GPBPUD), 0x6F9Cu);
    EXPECT_EQ(AT(kGpioCtrl, C, GPCMUX1), 0x6FA6u);
    EXPECT_EQ(AT(kGpioCtrl, C, GPCMUX2), 0x6FA8u);
    EXPECT_EQ(AT(kGpioCtrl, C, GPCDIR), 0x6FAAu);
    EXPECT_EQ(AT(kGpioCtrl, C, GPCPUD), 0x6FACu);
    EXPECT_LE(kGpioCtrl + WORDS(C), kGpioData);
    using D = nsnt_f28_gpio_data_regs_t;
    EXPECT_EQ(AT(kGpioData, D, GPADAT), 0x6FC0u);
    EXPECT_EQ(AT(kGpioData, D, GPASET), 0x6FC2u);
    EXPECT_EQ(AT(kGpioData, D, GPACLEAR), 0x6FC4u);
    EXPECT_EQ(AT(kGpioData, D, GPATOGGLE), 0x6FC6u);
    EXPECT_EQ(AT(kGpioData, D, GPBDAT), 0x6FC8u);
    EXPECT_EQ(AT(kGpioData, D, GPBSET), 0x6FCAu);
    EXPECT_EQ(AT(kGpioData, D, GPBCLEAR), 0x6FCCu);
    EXPECT_EQ(AT(kGpioData, D, GPCDAT), 0x6FD0u);
    EXPECT_LE(kGpioData + WORDS(D), kGpioInt);
}

// SPRS439 "ePWM1-6 Control and Status Registers"; DSP2833x_EPwm.h:411-443
// (TBPHSHR:TBPHS and CMPAHR:CMPA are 32-bit pairs, the high-resolution word low).
TEST(RegsLayout, EpwmAddresses)
{
    using T = nsnt_f28_epwm_regs_t;
    EXPECT_EQ(AT(kEpwm1, T, TBCTL), 0x6800u);
    EXPECT_EQ(AT(kEpwm1, T, TBSTS), 0x6801u);
    EXPECT_EQ(AT(kEpwm1, T, TBPHSHR), 0x6802u);
    EXPECT_EQ(AT(kEpwm1, T, TBPHS), 0x6803u);
    EXPECT_EQ(AT(kEpwm1, T, TBCTR), 0x6804u);
    EXPECT_EQ(AT(kEpwm1, T, TBPRD), 0x6805u);
    EXPECT_EQ(AT(kEpwm1, T, CMPCTL), 0x6807u);
    EXPECT_EQ(AT(kEpwm1, T, CMPAHR), 0x6808u);
    EXPECT_EQ(AT(kEpwm1, T, CMPA), 0x6809u);
    EXPECT_EQ(AT(kEpwm1, T, CMPB), 0x680Au);
    EXPECT_EQ(AT(kEpwm1, T, AQCTLA), 0x680Bu);
    EXPECT_EQ(AT(kEpwm1, T, AQCTLB), 0x680Cu);
    EXPECT_EQ(AT(kEpwm1, T, AQSFRC), 0x680Du);
    EXPECT_EQ(AT(kEpwm1, T, AQCSFRC), 0x680Eu);
    EXPECT_EQ(AT(kEpwm1, T, DBCTL), 0x680Fu);
    EXPECT_EQ(AT(kEpwm1, T, DBRED), 0x6810u);
    EXPECT_EQ(AT(kEpwm1, T, DBFED), 0x6811u);
    EXPECT_EQ(AT(kEpwm1, T, TZSEL), 0x6812u);
    EXPECT_EQ(AT(kEpwm1, T, TZCTL), 0x6814u);
    EXPECT_EQ(AT(kEpwm1, T, TZEINT), 0x6815u);
    EXPECT_EQ(AT(kEpwm1, T, TZFLG), 0x6816u);
    EXPECT_EQ(AT(kEpwm1, T, TZCLR), 0x6817u);
    EXPECT_EQ(AT(kEpwm1, T, TZFRC), 0x6818u);
    EXPECT_EQ(AT(kEpwm1, T, ETSEL), 0x6819u);
    EXPECT_EQ(AT(kEpwm1, T, ETPS), 0x681Au);
    EXPECT_EQ(AT(kEpwm1, T, ETFLG), 0x681Bu);
    EXPECT_EQ(AT(kEpwm1, T, ETCLR), 0x681Cu);
    EXPECT_EQ(AT(kEpwm1, T, ETFRC), 0x681Du);
    EXPECT_EQ(AT(kEpwm1, T, PCCTL), 0x681Eu);
    EXPECT_EQ(AT(kEpwm1, T, HRCNFG), 0x6820u);
    EXPECT_EQ(AT(kEpwm2, T, TBCTL), 0x6840u);
    EXPECT_EQ(AT(kEpwm2, T, TBPRD), 0x6845u);
    EXPECT_EQ(AT(kEpwm2, T, CMPA), 0x6849u);
    EXPECT_EQ(AT(kEpwm2, T, AQCSFRC), 0x684Eu);
    EXPECT_LE(kEpwm1 + WORDS(T), kEpwm2);
    EXPECT_LE(kEpwm2 + WORDS(T), kEpwm3);
}

// SPRUG04 "TBCTL", "CMPCTL", "AQCTLx", "AQCSFRC" figures;
// DSP2833x_EPwm.h:56-65, 91-100, 111-118, 146-149.
TEST(RegsLayout, EpwmBits)
{
    EXPECT_EQ(NSNT_F28_TBCTL_CTRMODE_MASK, field(1, 0));
    EXPECT_EQ(NSNT_F28_TBCTL_CTRMODE_UP, 0u);
    EXPECT_EQ(NSNT_F28_TBCTL_CTRMODE_FREEZE, 3u);
    EXPECT_EQ(NSNT_F28_TBCTL_PHSEN, bit(2));
    EXPECT_EQ(NSNT_F28_TBCTL_PRDLD_IMMEDIATE, bit(3));
    EXPECT_EQ(NSNT_F28_TBCTL_SYNCOSEL_SHIFT, 4u);
    EXPECT_EQ(NSNT_F28_TBCTL_SYNCOSEL_OFF, 3u << 4) << "SYNCOSEL 11b: sync out disabled";
    EXPECT_EQ(NSNT_F28_TBCTL_HSPCLKDIV_SHIFT, 7u);  // 9:7
    EXPECT_EQ(NSNT_F28_TBCTL_CLKDIV_SHIFT, 10u);    // 12:10
    EXPECT_EQ(NSNT_F28_TBCTL_FREE_SOFT_SHIFT, 14u); // 15:14
    EXPECT_EQ(NSNT_F28_CMPCTL_LOADAMODE_ZERO, 0u);  // LOADAMODE 1:0 = 00: load at CTR = 0
    EXPECT_EQ(NSNT_F28_AQ_ZRO_SHIFT, 0u);
    EXPECT_EQ(NSNT_F28_AQ_PRD_SHIFT, 2u);
    EXPECT_EQ(NSNT_F28_AQ_CAU_SHIFT, 4u);
    EXPECT_EQ(NSNT_F28_AQ_CAD_SHIFT, 6u);
    EXPECT_EQ(NSNT_F28_AQ_CLEAR, 1u); // 01b: clear (low)
    EXPECT_EQ(NSNT_F28_AQ_SET, 2u);   // 10b: set (high)
    EXPECT_EQ(NSNT_F28_AQCSFRC_CSFA_MASK, field(1, 0));
    EXPECT_EQ(NSNT_F28_AQCSFRC_CSFA_NONE, 0u);
    EXPECT_EQ(NSNT_F28_AQCSFRC_CSFA_LOW, 1u); // 01b: forced continuously low
}

// SPRUG04 "TBCTL" FREE_SOFT codes and "TZSEL", "TZCTL", "TZEINT", "TZFLG",
// "TZCLR", "TZFRC" figures; DSP2833x_EPwm.h:183-197, 208-211, 222-226,
// 237-241, 252-256, 267-271; the TZCTL codes as C2000Ware's
// DSP2833x_EPwm_defines.h lines 192-195 name them (10b = force low).
TEST(RegsLayout, EpwmTripZoneBits)
{
    EXPECT_EQ(NSNT_F28_TBCTL_FREE_SOFT_CYCLE_END, 1u << 14) << "FREE_SOFT = 01";
    EXPECT_EQ(NSNT_F28_TZSEL_OSHT(1u), bit(8));
    EXPECT_EQ(NSNT_F28_TZSEL_OSHT(6u), bit(13));
    EXPECT_EQ(NSNT_F28_TZ_INPUTS, 6u);
    EXPECT_EQ(NSNT_F28_TZCTL_TZA_SHIFT, 0u); // TZA 1:0
    EXPECT_EQ(NSNT_F28_TZCTL_TZB_SHIFT, 2u); // TZB 3:2
    EXPECT_EQ(NSNT_F28_TZ_ACTION_LOW, 2u);
    EXPECT_EQ(NSNT_F28_TZ_INT, bit(0));
    EXPECT_EQ(NSNT_F28_TZ_CBC, bit(1));
    EXPECT_EQ(NSNT_F28_TZ_OST, bit(2));
}

// SPRS439 "eQEP Control and Status Registers"; DSP2833x_EQep.h:227-253.
TEST(RegsLayout, EqepAddresses)
{
    using T = nsnt_f28_eqep_regs_t;
    EXPECT_EQ(AT(kEqep1, T, QPOSCNT), 0x6B00u);
    EXPECT_EQ(AT(kEqep1, T, QPOSINIT), 0x6B02u);
    EXPECT_EQ(AT(kEqep1, T, QPOSMAX), 0x6B04u);
    EXPECT_EQ(AT(kEqep1, T, QPOSCMP), 0x6B06u);
    EXPECT_EQ(AT(kEqep1, T, QPOSILAT), 0x6B08u);
    EXPECT_EQ(AT(kEqep1, T, QPOSSLAT), 0x6B0Au);
    EXPECT_EQ(AT(kEqep1, T, QPOSLAT), 0x6B0Cu);
    EXPECT_EQ(AT(kEqep1, T, QUTMR), 0x6B0Eu);
    EXPECT_EQ(AT(kEqep1, T, QUPRD), 0x6B10u);
    EXPECT_EQ(AT(kEqep1, T, QWDTMR), 0x6B12u);
    EXPECT_EQ(AT(kEqep1, T, QWDPRD), 0x6B13u);
    EXPECT_EQ(AT(kEqep1, T, QDECCTL), 0x6B14u);
    EXPECT_EQ(AT(kEqep1, T, QEPCTL), 0x6B15u);
    EXPECT_EQ(AT(kEqep1, T, QCAPCTL), 0x6B16u);
    EXPECT_EQ(AT(kEqep1, T, QPOSCTL), 0x6B17u);
    EXPECT_EQ(AT(kEqep1, T, QEINT), 0x6B18u);
    EXPECT_EQ(AT(kEqep1, T, QFLG), 0x6B19u);
    EXPECT_EQ(AT(kEqep1, T, QCLR), 0x6B1Au);
    EXPECT_EQ(AT(kEqep1, T, QFRC), 0x6B1Bu);
    EXPECT_EQ(AT(kEqep1, T, QEPSTS), 0x6B1Cu);
    EXPECT_EQ(AT(kEqep1, T, QCTMR), 0x6B1Du);
    EXPECT_EQ(AT(kEqep1, T, QCPRD), 0x6B1Eu);
    EXPECT_EQ(AT(kEqep1, T, QCTMRLAT), 0x6B1Fu);
    EXPECT_EQ(AT(kEqep1, T, QCPRDLAT), 0x6B20u);
    EXPECT_EQ(AT(kEqep2, T, QPOSCNT), 0x6B40u);
    EXPECT_EQ(AT(kEqep2, T, QPOSLAT), 0x6B4Cu);
    EXPECT_EQ(AT(kEqep2, T, QFLG), 0x6B59u);
    EXPECT_LE(kEqep1 + WORDS(T), kEqep2);
}

// SPRUG05 "QDECCTL", "QEPCTL", "QFLG/QCLR", "QEPSTS" figures;
// DSP2833x_EQep.h:57-68, 79-90, 156-169, 210-219.
TEST(RegsLayout, EqepBits)
{
    EXPECT_EQ(NSNT_F28_QDECCTL_QSRC_QUADRATURE, 0u); // QSRC 15:14 = 00
    EXPECT_EQ(NSNT_F28_QDECCTL_SWAP, bit(10));
    EXPECT_EQ(NSNT_F28_QEPCTL_WDE, bit(0));
    EXPECT_EQ(NSNT_F28_QEPCTL_UTE, bit(1));
    EXPECT_EQ(NSNT_F28_QEPCTL_QCLM, bit(2));
    EXPECT_EQ(NSNT_F28_QEPCTL_QPEN, bit(3));
    EXPECT_EQ(NSNT_F28_QEPCTL_PCRM_SHIFT, 12u);       // 13:12
    EXPECT_EQ(NSNT_F28_QEPCTL_PCRM_MAXPOS, 1u << 12); // 01b: reset on the maximum position
    EXPECT_EQ(NSNT_F28_QEPCTL_FREE_SOFT_SHIFT, 14u);  // 15:14
    EXPECT_EQ(NSNT_F28_QFLG_INT, bit(0));
    EXPECT_EQ(NSNT_F28_QFLG_PCE, bit(1));
    EXPECT_EQ(NSNT_F28_QFLG_QPE, bit(2)); // PHE in TI's header
    EXPECT_EQ(NSNT_F28_QFLG_UTO, bit(11));
    EXPECT_EQ(NSNT_F28_QEPSTS_PCEF, bit(0));
    EXPECT_EQ(NSNT_F28_QEPSTS_QDF, bit(5));
}

// SPRS439 "SPI-A Registers"; DSP2833x_Spi.h:176-192: SPIDAT directly after
// SPITXBUF, then SPIFFTX, SPIFFRX, SPIFFCT, two reserved words, SPIPRI.
TEST(RegsLayout, SpiAddresses)
{
    using T = nsnt_f28_spi_regs_t;
    EXPECT_EQ(AT(kSpiA, T, SPICCR), 0x7040u);
    EXPECT_EQ(AT(kSpiA, T, SPICTL), 0x7041u);
    EXPECT_EQ(AT(kSpiA, T, SPISTS), 0x7042u);
    EXPECT_EQ(AT(kSpiA, T, SPIBRR), 0x7044u);
    EXPECT_EQ(AT(kSpiA, T, SPIRXEMU), 0x7046u);
    EXPECT_EQ(AT(kSpiA, T, SPIRXBUF), 0x7047u);
    EXPECT_EQ(AT(kSpiA, T, SPITXBUF), 0x7048u);
    EXPECT_EQ(AT(kSpiA, T, SPIDAT), 0x7049u);
    EXPECT_EQ(AT(kSpiA, T, SPIFFTX), 0x704Au);
    EXPECT_EQ(AT(kSpiA, T, SPIFFRX), 0x704Bu);
    EXPECT_EQ(AT(kSpiA, T, SPIFFCT), 0x704Cu);
    EXPECT_EQ(AT(kSpiA, T, SPIPRI), 0x704Fu);
    EXPECT_LE(kSpiA + WORDS(T), kSciA);
}

// SPRUEU3 "SPICCR", "SPICTL", "SPISTS", "SPIFFTX", "SPIFFRX" figures;
// DSP2833x_Spi.h:59-67, 78-86, 110-116, 127-133, 144-149.
TEST(RegsLayout, SpiBits)
{
    EXPECT_EQ(NSNT_F28_SPICCR_SPICHAR_MASK, field(3, 0)); // character length - 1
    EXPECT_EQ(NSNT_F28_SPICCR_SPILBK, bit(4));
    EXPECT_EQ(NSNT_F28_SPICCR_CLKPOLARITY, bit(6));
    EXPECT_EQ(NSNT_F28_SPICCR_SPISWRESET, bit(7));
    EXPECT_EQ(NSNT_F28_SPICTL_SPIINTENA, bit(0));
    EXPECT_EQ(NSNT_F28_SPICTL_TALK, bit(1));
    EXPECT_EQ(NSNT_F28_SPICTL_MASTER, bit(2));
    EXPECT_EQ(NSNT_F28_SPICTL_CLK_PHASE, bit(3));
    EXPECT_EQ(NSNT_F28_SPISTS_INT_FLAG, bit(6));
    EXPECT_EQ(NSNT_F28_SPISTS_OVERRUN, bit(7));
    EXPECT_EQ(NSNT_F28_SPIFFTX_TXFIFO_RST, bit(13));
    EXPECT_EQ(NSNT_F28_SPIFFTX_SPIFFENA, bit(14));
    EXPECT_EQ(NSNT_F28_SPIFFTX_SPIRST, bit(15));
    EXPECT_EQ(NSNT_F28_SPIFFRX_RXFFST_MASK, field(12, 8));
    EXPECT_EQ(NSNT_F28_SPIFFRX_RXFFST_SHIFT, 8u);
    EXPECT_EQ(NSNT_F28_SPIFFRX_RXFIFO_RST, bit(13));
    EXPECT_EQ(NSNT_F28_SPIFFRX_RXFFOVFCLR, bit(14));
    EXPECT_EQ(NSNT_F28_SPIFFRX_RXFFOVF, bit(15));
    EXPECT_EQ(NSNT_F28_SPIBRR_MIN, 3u); // SPRUEU3: baud = LSPCLK / (SPIBRR + 1) for SPIBRR 3..127
    EXPECT_EQ(NSNT_F28_SPIBRR_MAX, 127u);
}

// SPRS439 "CAN Register Map" (eCAN-A); DSP2833x_ECan.h:955-982 (control and
// status, all 32-bit), 1082-1087 (mailbox), 1130-1135 (LAM).
TEST(RegsLayout, EcanAddresses)
{
    using T = nsnt_f28_ecan_regs_t;
    EXPECT_EQ(AT(kEcanA, T, CANME), 0x6000u);
    EXPECT_EQ(AT(kEcanA, T, CANMD), 0x6002u);
    EXPECT_EQ(AT(kEcanA, T, CANTRS), 0x6004u);
    EXPECT_EQ(AT(kEcanA, T, CANTRR), 0x6006u);
    EXPECT_EQ(AT(kEcanA, T, CANTA), 0x6008u);
    EXPECT_EQ(AT(kEcanA, T, CANAA), 0x600Au);
    EXPECT_EQ(AT(kEcanA, T, CANRMP), 0x600Cu);
    EXPECT_EQ(AT(kEcanA, T, CANRML), 0x600Eu);
    EXPECT_EQ(AT(kEcanA, T, CANRFP), 0x6010u);
    EXPECT_EQ(AT(kEcanA, T, CANGAM), 0x6012u);
    EXPECT_EQ(AT(kEcanA, T, CANMC), 0x6014u);
    EXPECT_EQ(AT(kEcanA, T, CANBTC), 0x6016u);
    EXPECT_EQ(AT(kEcanA, T, CANES), 0x6018u);
    EXPECT_EQ(AT(kEcanA, T, CANTEC), 0x601Au);
    EXPECT_EQ(AT(kEcanA, T, CANREC), 0x601Cu);
    EXPECT_EQ(AT(kEcanA, T, CANGIF0), 0x601Eu);
    EXPECT_EQ(AT(kEcanA, T, CANGIM), 0x6020u);
    EXPECT_EQ(AT(kEcanA, T, CANGIF1), 0x6022u);
    EXPECT_EQ(AT(kEcanA, T, CANMIM), 0x6024u);
    EXPECT_EQ(AT(kEcanA, T, CANMIL), 0x6026u);
    EXPECT_EQ(AT(kEcanA, T, CANOPC), 0x6028u);
    EXPECT_EQ(AT(kEcanA, T, CANTIOC), 0x602Au);
    EXPECT_EQ(AT(kEcanA, T, CANRIOC), 0x602Cu);
    EXPECT_EQ(AT(kEcanA, T, CANTSC), 0x602Eu);
    EXPECT_EQ(AT(kEcanA, T, CANTOC), 0x6030u);
    EXPECT_EQ(AT(kEcanA, T, CANTOS), 0x6032u);
    EXPECT_LE(kEcanA + WORDS(T), kEcanALam);
    using L = nsnt_f28_ecan_lam_regs_t;
    EXPECT_EQ(AT(kEcanALam, L, LAM[0]), 0x6040u);
    EXPECT_EQ(AT(kEcanALam, L, LAM[31]), 0x607Eu);
    EXPECT_LE(kEcanALam + WORDS(L), kEcanAMots);
    using M = nsnt_f28_ecan_mboxes_t;
    EXPECT_EQ(AT(kEcanAMbox, M, mbox[0].MSGID), 0x6100u);
    EXPECT_EQ(AT(kEcanAMbox, M, mbox[0].MSGCTRL), 0x6102u);
    EXPECT_EQ(AT(kEcanAMbox, M, mbox[0].MDL), 0x6104u);
    EXPECT_EQ(AT(kEcanAMbox, M, mbox[0].MDH), 0x6106u);
    EXPECT_EQ(AT(kEcanAMbox, M, mbox[16].MSGID), 0x6180u);
    EXPECT_EQ(AT(kEcanAMbox, M, mbox[31].MSGID), 0x61F8u);
    EXPECT_EQ(AT(kEcanAMbox, M, mbox[31].MDH), 0x61FEu);
    EXPECT_EQ(kEcanAMbox + WORDS(M), 0x6200u) << "eCAN-B's frame starts at 0x6200 (cmd:91)";
}

// SPRUEU1 "CANES", "CANMC", "CANBTC", "CANGIM", "CANTIOC", "MSGID",
// "MSGCTRL" figures; DSP2833x_ECan.h:541-559, 492-507, 520-528, 633-649,
// 827-832, 991-998, 1011-1018.
TEST(RegsLayout, EcanBits)
{
    EXPECT_EQ(NSNT_F28_CANES_PDA, bit(3));
    EXPECT_EQ(NSNT_F28_CANES_CCE, bit(4));
    EXPECT_EQ(NSNT_F28_CANES_EW, bit(16));
    EXPECT_EQ(NSNT_F28_CANES_EP, bit(17));
    EXPECT_EQ(NSNT_F28_CANES_BO, bit(18));
    EXPECT_EQ(NSNT_F28_CANMC_MBNR_MASK, field(4, 0));
    EXPECT_EQ(NSNT_F28_CANMC_SRES, bit(5));
    EXPECT_EQ(NSNT_F28_CANMC_STM, bit(6));
    EXPECT_EQ(NSNT_F28_CANMC_ABO, bit(7));
    EXPECT_EQ(NSNT_F28_CANMC_CDR, bit(8));
    EXPECT_EQ(NSNT_F28_CANMC_DBO, bit(10));
    EXPECT_EQ(NSNT_F28_CANMC_PDR, bit(11));
    EXPECT_EQ(NSNT_F28_CANMC_CCR, bit(12));
    EXPECT_EQ(NSNT_F28_CANMC_SCB, bit(13));
    EXPECT_EQ(NSNT_F28_CANMC_SUSP, bit(16));
    EXPECT_EQ(NSNT_F28_CANBTC_TSEG2_SHIFT, 0u); // TSEG2REG 2:0
    EXPECT_EQ(NSNT_F28_CANBTC_TSEG1_SHIFT, 3u); // TSEG1REG 6:3
    EXPECT_EQ(NSNT_F28_CANBTC_SAM, bit(7));
    EXPECT_EQ(NSNT_F28_CANBTC_SJW_SHIFT, 8u);  // SJWREG 9:8
    EXPECT_EQ(NSNT_F28_CANBTC_BRP_SHIFT, 16u); // BRPREG 23:16
    EXPECT_EQ(NSNT_F28_CANIOC_FUNC, bit(3));   // TXFUNC / RXFUNC
    EXPECT_EQ(NSNT_F28_CANGIM_I0EN, bit(0));
    EXPECT_EQ(NSNT_F28_MSGID_IDE, bit(31));
    EXPECT_EQ(NSNT_F28_MSGID_AME, bit(30));
    EXPECT_EQ(NSNT_F28_MSGID_AAM, bit(29));
    EXPECT_EQ(NSNT_F28_MSGID_STD_MASK, field(28, 18));
    EXPECT_EQ(NSNT_F28_MSGID_STD_SHIFT, 18u);
    EXPECT_EQ(NSNT_F28_MSGID_EXT_MASK, field(28, 0));
    EXPECT_EQ(NSNT_F28_MSGCTRL_DLC_MASK, field(3, 0));
    EXPECT_EQ(NSNT_F28_MSGCTRL_RTR, bit(4));
    EXPECT_EQ(NSNT_F28_MSGCTRL_TPL_SHIFT, 8u); // TPL 12:8
}

// F28335.cmd places each register block on TI's frame: every MEMORY range
// the blocks use starts at TI's origin, holds the whole block, and ends
// before the next TI frame.
TEST(RegsLayout, LinkerFileOriginsAreTis)
{
    std::ifstream in(NSNT_F28_CMD_FILE);
    ASSERT_TRUE(in) << "cannot open " << NSNT_F28_CMD_FILE;
    std::stringstream text;
    text << in.rdbuf();
    const std::string cmd = text.str();
    const std::regex entry(R"((\w+)\s*:\s*origin\s*=\s*0x([0-9A-Fa-f]+)\s*,\s*length\s*=\s*0x([0-9A-Fa-f]+))");
    std::map<std::string, std::pair<uint32_t, uint32_t>> ranges;
    for (auto it = std::sregex_iterator(cmd.begin(), cmd.end(), entry); it != std::sregex_iterator(); ++it) {
        ranges[(*it)[1].str()] = {static_cast<uint32_t>(std::stoul((*it)[2].str(), nullptr, 16)),
                                  static_cast<uint32_t>(std::stoul((*it)[3].str(), nullptr, 16))};
    }
    struct Frame {
        const char *name;
        uint32_t ti_origin;
        uint32_t block_words;
        uint32_t ti_next_frame;
    };
    const Frame frames[] = {
        {"FLASH_REGS", kFlashRegs, WORDS(nsnt_f28_flash_regs_t), 0x0AE0u}, // CSM at 0x0AE0 (cmd:67)
        {"CPU_TIMER0", kCpuTimer0, WORDS(nsnt_f28_cpu_timer_regs_t), kCpuTimer1},
        {"CPU_TIMER1", kCpuTimer1, WORDS(nsnt_f28_cpu_timer_regs_t), kCpuTimer2},
        {"CPU_TIMER2", kCpuTimer2, WORDS(nsnt_f28_cpu_timer_regs_t), 0x0C18u},
        {"PIE_CTRL", kPieCtrl, WORDS(nsnt_f28_pie_ctrl_regs_t), kPieVect},
        {"PIE_VECT", kPieVect, kWordsPerVector * NSNT_F28_PIE_VECTORS, 0x0E00u},
        {"ECANA", kEcanA, WORDS(nsnt_f28_ecan_regs_t), kEcanALam},
        {"ECANA_LAM", kEcanALam, WORDS(nsnt_f28_ecan_lam_regs_t), kEcanAMots},
        {"ECANA_MBOX", kEcanAMbox, WORDS(nsnt_f28_ecan_mboxes_t), 0x6200u},
        {"EPWM1", kEpwm1, WORDS(nsnt_f28_epwm_regs_t), kEpwm2},
        {"EPWM2", kEpwm2, WORDS(nsnt_f28_epwm_regs_t), kEpwm3},
        {"EQEP1", kEqep1, WORDS(nsnt_f28_eqep_regs_t), kEqep2},
        {"EQEP2", kEqep2, WORDS(nsnt_f28_eqep_regs_t), 0x6B80u},
        {"GPIOCTRL", kGpioCtrl, WORDS(nsnt_f28_gpio_ctrl_regs_t), kGpioData},
        {"GPIODATA", kGpioData, WORDS(nsnt_f28_gpio_data_regs_t), kGpioInt},
        {"SYSCTRL", kSysCtrl, WORDS(nsnt_f28_sysctrl_regs_t), 0x7030u},
        {"SPIA", kSpiA, WORDS(nsnt_f28_spi_regs_t), kSciA},
    };
    for (const Frame &f : frames) {
        const auto r = ranges.find(f.name);
        ASSERT_NE(r, ranges.end()) << f.name << " missing from " << NSNT_F28_CMD_FILE;
        EXPECT_EQ(r->second.first, f.ti_origin) << f.name << ": origin is not TI's";
        EXPECT_GE(r->second.second, f.block_words) << f.name << ": range shorter than the block";
        EXPECT_LE(r->second.first + r->second.second, f.ti_next_frame) << f.name << ": range runs into the next frame";
    }
}

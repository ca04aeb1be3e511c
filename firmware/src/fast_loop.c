/* fast_loop.c - the wheel PI pair, the stop ramp and the fault policy. */
#include "nsnt/fast_loop.h"

#include <stddef.h>

#include "nsnt/mathf.h"
#include "nsnt/telemetry.h"

/* docs/architecture.md ("Fault policy") gives the reason for each row. */
const nsnt_fault_policy_row_t nsnt_fault_policy[] = {
    {NSNT_FAULT_SOURCE_CORE, NSNT_FAULT_SENSOR, NSNT_REACT_ZERO_PERIOD},
    {NSNT_FAULT_SOURCE_CORE, NSNT_FAULT_REFERENCE, NSNT_REACT_ZERO_PERIOD},
    {NSNT_FAULT_SOURCE_CORE, NSNT_FAULT_NONFINITE_CMD, NSNT_REACT_RAMP_CUT},
    {NSNT_FAULT_SOURCE_CORE, NSNT_FAULT_NOT_INIT, NSNT_REACT_CUT},
    {NSNT_FAULT_SOURCE_CORE, NSNT_FAULT_CAMERA_SILENT, NSNT_REACT_TASK_RAMP_HOLD},
    {NSNT_FAULT_SOURCE_CORE, NSNT_FAULT_CLOCK_STEP, NSNT_REACT_RAMP_CUT},
    {NSNT_FAULT_SOURCE_CORE, NSNT_FAULT_ESTIMATE, NSNT_REACT_ZERO_PERIOD},
    {NSNT_FAULT_SOURCE_CORE, NSNT_FAULT_JOINT_LIMIT, NSNT_REACT_RAMP_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_TASK_OVERRUN, NSNT_REACT_RAMP_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_TASK_MISSED, NSNT_REACT_RAMP_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_FAST_OVERRUN, NSNT_REACT_RAMP_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_WATCHDOG_RESET, NSNT_REACT_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_UNEXPECTED_ISR, NSNT_REACT_RAMP_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_CLOCK, NSNT_REACT_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_ILLEGAL_INSTR, NSNT_REACT_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_OPERATOR_ESTOP, NSNT_REACT_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_OPERATOR_STOP, NSNT_REACT_RAMP_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_LINK_LOST, NSNT_REACT_RAMP_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_NOT_ARMED, NSNT_REACT_CUT},
    {NSNT_FAULT_SOURCE_TARGET, NSNT_TARGET_FAULT_DRIVE_FAULT, NSNT_REACT_CUT},
};

const uint16_t nsnt_fault_policy_rows = (uint16_t)(sizeof nsnt_fault_policy / sizeof nsnt_fault_policy[0]);

nsnt_fault_reaction_t nsnt_fault_reaction(nsnt_fault_source_t source, uint16_t bit)
{
    uint16_t i;
    for (i = 0u; i < nsnt_fault_policy_rows; ++i) {
        if (nsnt_fault_policy[i].source == source && nsnt_fault_policy[i].bit == bit) {
            return nsnt_fault_policy[i].reaction;
        }
    }
    return NSNT_REACT_RAMP_CUT;
}

uint16_t nsnt_fault_latching(nsnt_fault_source_t source, uint16_t bits)
{
    uint16_t latching = 0u;
    uint16_t bit;
    for (bit = 1u; bit != 0u; bit = (uint16_t)(bit << 1u)) {
        if ((bits & bit) != 0u) {
            const nsnt_fault_reaction_t r = nsnt_fault_reaction(source, bit);
            if (r == NSNT_REACT_RAMP_CUT || r == NSNT_REACT_CUT) {
                latching = (uint16_t)(latching | bit);
            }
        }
    }
    return latching;
}

float nsnt_stop_ramp_factor(uint32_t elapsed_steps, float dt_s, float ramp_s)
{
    const float elapsed_s = (float)elapsed_steps * dt_s;
    const float f = 1.0f - elapsed_s / ramp_s;
    return f > 0.0f ? f : 0.0f;
}

nsnt_check_t nsnt_stop_ramp_check(float ramp_s)
{
    const int16_t ok = (int16_t)(nsnt_isfinite(ramp_s) && ramp_s > 0.0f);
    return nsnt_check_make(ok ? NSNT_OK : NSNT_ERR_STOP_RAMP, 0u, NSNT_WARN_NONE);
}

nsnt_check_t nsnt_fast_loop_check(const nsnt_fast_loop_cfg_t *cfg)
{
    nsnt_check_t check;
    if (cfg == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    check = nsnt_wheel_pi_check(&cfg->pi);
    if (check.status == NSNT_OK) {
        check = nsnt_stop_ramp_check(cfg->stop_ramp_s);
    }
    return check;
}

void nsnt_fast_loop_init(nsnt_fast_loop_t *fl, const nsnt_fast_loop_cfg_t *cfg)
{
    fl->cfg = *cfg;
    fl->core = NSNT_CORE_FLOAT;
    nsnt_fast_loop_rearm(fl);
#if !NSNT_WITH_FLOAT_CORE
    if (nsnt_fast_loop_use_core(fl, NSNT_CORE_FIXED).status != NSNT_OK) {
        fl->cut = 1; /* no PI to run */
    }
#endif
}

/* Resets both wheel PIs of the loop's core. */
static void reset_pis(nsnt_fast_loop_t *fl)
{
    nsnt_wheel_pi_init(&fl->pi_right, &fl->cfg.pi);
    nsnt_wheel_pi_init(&fl->pi_left, &fl->cfg.pi);
#if NSNT_WITH_FIXED_CORE
    nsnt_wheel_pi_init_q(&fl->pi_q_right, &fl->pi_cfg_q);
    nsnt_wheel_pi_init_q(&fl->pi_q_left, &fl->pi_cfg_q);
#endif
}

nsnt_check_t nsnt_fast_loop_use_core(nsnt_fast_loop_t *fl, nsnt_core_t core)
{
    if (fl == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
#if NSNT_WITH_FLOAT_CORE
    if (core == NSNT_CORE_FLOAT) {
        fl->core = NSNT_CORE_FLOAT;
        reset_pis(fl);
        return nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
    }
#endif
#if NSNT_WITH_FIXED_CORE
    if (core == NSNT_CORE_FIXED) {
        const nsnt_check_t check = nsnt_wheel_pi_cfg_to_q(&fl->cfg.pi, &fl->pi_cfg_q);
        if (check.status == NSNT_OK) {
            fl->core = NSNT_CORE_FIXED;
            reset_pis(fl);
        }
        return check;
    }
#endif
    return nsnt_check_make(NSNT_ERR_CORE_UNAVAILABLE, 0u, NSNT_WARN_NONE);
}

void nsnt_fast_loop_saturated(const nsnt_fast_loop_t *fl, int16_t *right, int16_t *left)
{
#if NSNT_WITH_FIXED_CORE
    if (fl->core == NSNT_CORE_FIXED) {
        *right = fl->pi_q_right.saturated;
        *left = fl->pi_q_left.saturated;
        return;
    }
#endif
    *right = fl->pi_right.saturated;
    *left = fl->pi_left.saturated;
}

void nsnt_fast_loop_rearm(nsnt_fast_loop_t *fl)
{
    static const nsnt_fast_loop_t zero_state; /* nothing latched, drives allowed */
    const nsnt_fast_loop_t kept = *fl;        /* the configuration and the core stay */
    *fl = zero_state;
    fl->cfg = kept.cfg;
    fl->core = kept.core;
#if NSNT_WITH_FIXED_CORE
    fl->pi_cfg_q = kept.pi_cfg_q;
#endif
    reset_pis(fl);
}

/* One step of one wheel's PI in the loop's core; the fixed PI's float
 * boundary is here. */
static float pi_step(nsnt_fast_loop_t *fl, int16_t right, float setpoint_radps, float measured_radps,
                     int16_t drive_limit_sign)
{
#if NSNT_WITH_FIXED_CORE
    if (fl->core == NSNT_CORE_FIXED) {
        const int16_t finite = (int16_t)(nsnt_isfinite(setpoint_radps) && nsnt_isfinite(measured_radps));
        const nsnt_q24_t v =
            nsnt_wheel_pi_step_limited_q(right ? &fl->pi_q_right : &fl->pi_q_left, nsnt_q16_from_float(setpoint_radps),
                                         nsnt_q16_from_float(measured_radps), drive_limit_sign, finite);
        return nsnt_q24_to_float(v);
    }
#endif
    return nsnt_wheel_pi_step_limited(right ? &fl->pi_right : &fl->pi_left, setpoint_radps, measured_radps,
                                      drive_limit_sign);
}

/* Applies the policy to every bit of fault_bits from source; returns the
 * bits that latched a stop of the fast loop. */
static uint16_t react(nsnt_fast_loop_t *fl, nsnt_fault_source_t source, uint16_t fault_bits)
{
    uint16_t latched = 0u;
    uint16_t bit;
    for (bit = 1u; bit != 0u && fault_bits != 0u; bit = (uint16_t)(bit << 1u)) {
        if ((fault_bits & bit) == 0u) {
            continue;
        }
        fault_bits = (uint16_t)(fault_bits & ~bit);
        switch (nsnt_fault_reaction(source, bit)) {
        case NSNT_REACT_RAMP_CUT:
            latched = (uint16_t)(latched | bit);
            if (!fl->stopping) {
                fl->stopping = 1;
                fl->stop_steps = 0u;
            }
            break;
        case NSNT_REACT_CUT:
            latched = (uint16_t)(latched | bit);
            fl->cut = 1;
            break;
        case NSNT_REACT_ZERO_PERIOD:    /* the core already zeroed that period's command */
        case NSNT_REACT_TASK_RAMP_HOLD: /* the task ramps and holds its own command */
        default:
            break;
        }
    }
    return latched;
}

nsnt_fast_loop_out_t nsnt_fast_loop_step(nsnt_fast_loop_t *fl, const nsnt_fast_loop_in_t *in)
{
    nsnt_fast_loop_out_t out;
    float right_radps = in->setpoint_right_radps;
    float left_radps = in->setpoint_left_radps;

    fl->latched_core = (uint16_t)(fl->latched_core | react(fl, NSNT_FAULT_SOURCE_CORE, in->core_faults));
    fl->latched_target = (uint16_t)(fl->latched_target | react(fl, NSNT_FAULT_SOURCE_TARGET, in->target_faults));

    out.stop_factor = 1.0f;
    if (fl->stopping && !fl->cut) {
        /* The step that latched is already the ramp's first. */
        if (fl->stop_steps < 0xFFFFFFFFuL) {
            ++fl->stop_steps;
        }
        out.stop_factor = nsnt_stop_ramp_factor(fl->stop_steps, fl->cfg.pi.dt_s, fl->cfg.stop_ramp_s);
        if (!(out.stop_factor > 0.0f)) {
            fl->cut = 1; /* at rest after the ramp: the drives go off */
        }
        right_radps *= out.stop_factor;
        left_radps *= out.stop_factor;
    }
    if (fl->cut) {
        /* Integrators cleared so that a re-arm starts clean. */
        reset_pis(fl);
        out.voltage_right_V = 0.0f;
        out.voltage_left_V = 0.0f;
        out.drives_enabled = 0;
        out.stop_factor = 0.0f;
        return out;
    }
    out.voltage_right_V = pi_step(fl, 1, right_radps, in->measured_right_radps, in->drive_limit_right);
    out.voltage_left_V = pi_step(fl, 0, left_radps, in->measured_left_radps, in->drive_limit_left);
    out.drives_enabled = 1;
    return out;
}

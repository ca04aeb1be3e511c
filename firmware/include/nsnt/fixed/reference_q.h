/*
 * nsnt/fixed/reference_q.h - the guidance reference in fixed point, twin of
 * nsnt/reference.h (the same paths, the same heading continuity and C2
 * check). Positions, the heading, the path's velocity and acceleration
 * in Q8.24 (each below 128). The Lissajous phases are the float generator's 2^64-per-turn
 * steps (formed at init by nsnt_ref_set_rate, in integers), so the phase at
 * period k is exact in integers here too; sin and cos take it in turns.
 */
#ifndef NSNT_FIXED_REFERENCE_Q_H
#define NSNT_FIXED_REFERENCE_Q_H

#include <stdint.h>

#include "nsnt/fixed/types_q.h"
#include "nsnt/reference.h"
#include "nsnt/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    nsnt_ref_kind_t kind;
    int16_t backward;               /* 1: the body faces against the direction of travel */
    nsnt_q24_t cx_m, cy_m;          /* Lissajous centre [m], Q8.24 */
    nsnt_q24_t ax_m, ay_m;          /* amplitudes [m], Q8.24 */
    nsnt_q24_t ax_wx, ay_wy;        /* a w [m/s], Q8.24 */
    nsnt_q24_t ax_wx2, ay_wy2;      /* a w^2 [m/s^2], Q8.24 */
    nsnt_turn_t px_turns, py_turns; /* phases as turns */
    uint64_t step_turns_x;          /* wx / rate, 2^64 to the turn (nsnt_ref_gen_t) */
    uint64_t step_turns_y;
    nsnt_q24_t x0_m, y0_m;               /* line start [m], Q8.24 */
    nsnt_q24_t line_dx_mps, line_dy_mps; /* line velocity [m/s], Q8.24 */
    int64_t line_dx_q32, line_dy_q32;    /* line advance per period [m], Q32.32 */
    nsnt_q24_t min_speed_mps;            /* NSNT_REF_MIN_SPEED_MPS, Q8.24 */
    nsnt_q24_t theta_last_rad;           /* heading of the previous sample */
    int16_t has_last;
} nsnt_ref_gen_q_t;

/* Forms out from a generator after nsnt_ref_init and nsnt_ref_set_rate
 * (both successful), with no previous heading. Returns NSNT_ERR_Q_RANGE
 * when a coefficient does not fit its format, the path leaves +-128 m
 * (a line: at its start) or its speed could reach 128 m/s. Boundary: float in. */
nsnt_check_t nsnt_ref_gen_to_q(const nsnt_ref_gen_t *gen, nsnt_ref_gen_q_t *out);

/* As nsnt_ref_sample_step: the reference at period step, its heading
 * continued; NSNT_ERR_REF_SPEED_ZERO (out and the heading unchanged) below
 * the minimum speed. */
nsnt_status_t nsnt_ref_sample_step_q(nsnt_ref_gen_q_t *gen, uint32_t step, nsnt_ref_sample_q_t *out);

/* As nsnt_ref_rebase_heading: whole turns off the last heading beyond
 * NSNT_REF_HEADING_WINDOW_RAD; returns the turns taken off. */
int32_t nsnt_ref_rebase_heading_q(nsnt_ref_gen_q_t *gen);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_FIXED_REFERENCE_Q_H */

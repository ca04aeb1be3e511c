/*
 * nsnt/reference.h - the guidance reference q_Nr(t), u_Nr(t) for the last trailer.
 *
 * Both kinds define a path p(t) = (x(t), y(t)) with exact derivatives; the
 * direction says whether the trailer drives it forward (theta_Nr along the
 * path tangent, v_Nr = +|p'|) or backward (theta_Nr against it, v_Nr = -|p'|).
 * omega_Nr = (x' y'' - y' x'') / |p'|^2 in both cases. C1 holds by
 * construction; C2 (|p'| != 0) is checked on every sample.
 */
#ifndef NSNT_REFERENCE_H
#define NSNT_REFERENCE_H

#include <stdint.h>

#include "nsnt/status.h"
#include "nsnt/trig.h"
#include "nsnt/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    NSNT_REF_LISSAJOUS = 0, /* x = cx + ax sin(wx t + px), y = cy + ay sin(wy t + py) */
    NSNT_REF_LINE = 1       /* x = x0 + s t cos(psi),       y = y0 + s t sin(psi) */
} nsnt_ref_kind_t;

typedef enum {
    NSNT_DIR_FORWARD = 1,
    NSNT_DIR_BACKWARD = -1
} nsnt_direction_t;

/* Covers EA, EB, EC of Table I, circles (ax = ay, wx = wy, px = py + pi/2) and ellipses. */
typedef struct {
    float ax_m, ay_m;         /* amplitudes [m], not both 0 (a sign is a phase of pi) */
    float wx_radps, wy_radps; /* angular frequencies [rad/s] */
    float px_rad, py_rad;     /* phases [rad] */
    float cx_m, cy_m;         /* centre [m] */
} nsnt_lissajous_t;

typedef struct {
    float x0_m, y0_m;  /* position at t = 0 [m] */
    float heading_rad; /* direction of travel psi [rad] */
    float speed_mps;   /* s > 0 [m/s] */
} nsnt_line_t;

typedef struct {
    nsnt_ref_kind_t kind;
    nsnt_direction_t direction;
    nsnt_lissajous_t lissajous; /* used when kind == NSNT_REF_LISSAJOUS */
    nsnt_line_t line;           /* used when kind == NSNT_REF_LINE */
} nsnt_ref_cfg_t;

/* Path position and its first two time derivatives at one instant. */
typedef struct {
    float x_m, y_m;
    float dx_mps, dy_mps;
    float ddx_mps2, ddy_mps2;
} nsnt_path_point_t;

/* Beyond this |theta_Nr| [rad] (16 turns) nsnt_ref_rebase_heading() takes
 * whole turns off the continued heading, so that its float keeps a
 * resolution of 8e-6 rad however long the run. */
#define NSNT_REF_HEADING_WINDOW_RAD 100.0f

/* A reference generator: the configuration plus the last heading, so that
 * theta_Nr stays continuous over any number of revolutions, and, once a
 * rate is set, the Lissajous phases per control period as fixed-point
 * fractions of a turn (2^64 to the turn): the phase at period k is then
 * step_turns * k modulo one turn, exact in integers, so its precision does
 * not decay with run time as w * t in float does (t = 30,000 s has a float
 * resolution of 2 ms). */
typedef struct {
    nsnt_ref_cfg_t cfg;
    float theta_last_rad;  /* heading of the previous sample [rad] */
    int16_t has_last;      /* 0 until the first sample */
    int16_t has_rate;      /* 1 after nsnt_ref_set_rate */
    float dt_s;            /* 1 / rate [s] (the line's time) */
    uint64_t step_turns_x; /* wx / rate in turns, times 2^64, modulo 2^64 */
    uint64_t step_turns_y; /* wy / rate likewise */
} nsnt_ref_gen_t;

/* Returns NSNT_ERR_NONFINITE for a parameter that is not finite,
 * NSNT_ERR_REF_PARAM for one out of range (unknown kind or direction, both
 * amplitudes zero), NSNT_ERR_REF_SPEED_ZERO when the speed is zero
 * everywhere (line speed <= 0, or ax wx = ay wy = 0). Whether the speed
 * vanishes somewhere along a Lissajous curve depends on the time span: see
 * nsnt_ref_sample(). */
nsnt_check_t nsnt_ref_check(const nsnt_ref_cfg_t *cfg);

/* Returns the path point at t_s (stateless). */
nsnt_path_point_t nsnt_ref_path(const nsnt_ref_cfg_t *cfg, float t_s);

/* Initialises gen from cfg; returns the status of nsnt_ref_check(). */
nsnt_status_t nsnt_ref_init(nsnt_ref_gen_t *gen, const nsnt_ref_cfg_t *cfg);

/* Sets the control rate for nsnt_ref_sample_step (after nsnt_ref_init).
 * Returns NSNT_ERR_RATE unless rate_hz is finite and > 0. */
nsnt_status_t nsnt_ref_set_rate(nsnt_ref_gen_t *gen, float rate_hz);

/* nsnt_ref_sample at t = step / rate, the Lissajous phases taken from the
 * fixed-point turns of nsnt_ref_set_rate (needs it: NSNT_ERR_RATE without).
 * The same continuity of the heading and the same C2 check. */
nsnt_status_t nsnt_ref_sample_step(nsnt_ref_gen_t *gen, uint32_t step, nsnt_ref_sample_t *out);

/* Takes whole turns off the continued heading of the last sample when it
 * lies beyond NSNT_REF_HEADING_WINDOW_RAD, so that the next samples
 * continue from within one turn of zero. Returns the turns taken off (0
 * mostly): the caller moves every heading compared with the reference (the
 * estimate, the HAL's pose) by as many turns, which changes no physical
 * pose and no heading error. */
int32_t nsnt_ref_rebase_heading(nsnt_ref_gen_t *gen);

/* Writes the reference at t_s to out and returns NSNT_OK, or returns
 * NSNT_ERR_REF_SPEED_ZERO (C2) when |p'(t)| < NSNT_REF_MIN_SPEED_MPS, leaving
 * out and the heading history unchanged. The heading is continued from the
 * previous sample, so successive calls must differ by less than pi in
 * heading (at 100 Hz: |omega_Nr| < 314 rad/s). */
nsnt_status_t nsnt_ref_sample(nsnt_ref_gen_t *gen, float t_s, nsnt_ref_sample_t *out);

/* nsnt_ref_sample, also writing the sine and cosine of theta_Nr to
 * heading_sc (from the path's unit tangent, no reduction) on NSNT_OK. */
nsnt_status_t nsnt_ref_sample_sc(nsnt_ref_gen_t *gen, float t_s, nsnt_ref_sample_t *out, nsnt_sincos_t *heading_sc);

/* nsnt_ref_sample_step, also writing the sine and cosine of theta_Nr to
 * heading_sc on NSNT_OK. */
nsnt_status_t nsnt_ref_sample_step_sc(nsnt_ref_gen_t *gen, uint32_t step, nsnt_ref_sample_t *out,
                                      nsnt_sincos_t *heading_sc);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_REFERENCE_H */

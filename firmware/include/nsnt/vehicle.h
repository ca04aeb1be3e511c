/*
 * nsnt/vehicle.h - the parameters of a non-Standard N-Trailer and their checks.
 *
 * The same struct describes the true vehicle (in the simulator) and the
 * controller's model of it (eq. 29: L^_i = rho_i L_i, L^_hi = rho_hi L_hi).
 */
#ifndef NSNT_VEHICLE_H
#define NSNT_VEHICLE_H

#include <stdint.h>

#include "nsnt/config.h"
#include "nsnt/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The trailer chain. Element [i-1] holds trailer i; trailer 1 is hitched to the
 * tractor, trailer N is the guidance segment. */
typedef struct {
    uint16_t n_trailers;           /* N, 1..NSNT_MAX_TRAILERS */
    float L_m[NSNT_MAX_TRAILERS];  /* L_i > 0: hitch joint to axle of trailer i [m] */
    float Lh_m[NSNT_MAX_TRAILERS]; /* L_hi != 0: axle of segment i-1 to joint i [m];
                                        > 0 when the joint is behind that axle */
} nsnt_chain_t;

/* The unicycle-like tractor's drive geometry and wheel limit. */
typedef struct {
    float wheel_radius_m;        /* r > 0 [m] */
    float track_width_m;         /* b > 0, distance between the driven wheels [m] */
    float max_wheel_speed_radps; /* omega_m >= 0 [rad/s]; 0 switches the scaling block off */
} nsnt_tractor_t;

/* Returns the first violation in the chain: N out of range, L_i <= 0, A1
 * (L_hi == 0) or A3 (L_hi < 0 with |L_hi| >= L_i) as errors naming trailer i;
 * A2 (offsets of mixed signs) as the warning bit NSNT_WARN_A2_MIXED_SIGNS. */
nsnt_check_t nsnt_chain_check(const nsnt_chain_t *chain);

/* Returns NSNT_ERR_TRACTOR unless r > 0, b > 0 and omega_m >= 0, all finite. */
nsnt_check_t nsnt_tractor_check(const nsnt_tractor_t *tractor);

/* Returns the check of a real vehicle's tractor: nsnt_tractor_check, and
 * NSNT_ERR_NO_WHEEL_LIMIT for omega_m == 0 (no limit: the ideal SIL only,
 * where nothing bounds the commanded wheel speed). */
nsnt_check_t nsnt_tractor_check_limited(const nsnt_tractor_t *tractor);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_VEHICLE_H */

/* vehicle.c - checks of the vehicle parameters against the paper's assumptions. */
#include "nsnt/vehicle.h"

#include <stddef.h>

#include "nsnt/mathf.h"

nsnt_check_t nsnt_chain_check(const nsnt_chain_t *chain)
{
    uint16_t i;
    uint16_t n_positive = 0u;
    uint16_t n_negative = 0u;
    uint16_t warnings = NSNT_WARN_NONE;

    if (chain == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    if (chain->n_trailers < 1u || chain->n_trailers > NSNT_MAX_TRAILERS) {
        return nsnt_check_make(NSNT_ERR_N_RANGE, 0u, NSNT_WARN_NONE);
    }
    for (i = 0u; i < chain->n_trailers; ++i) {
        const float L = chain->L_m[i];
        const float Lh = chain->Lh_m[i];
        const uint16_t index = (uint16_t)(i + 1u);
        if (!nsnt_isfinite(L) || !nsnt_isfinite(Lh)) {
            return nsnt_check_make(NSNT_ERR_NONFINITE, index, NSNT_WARN_NONE);
        }
        if (!(L > 0.0f)) {
            return nsnt_check_make(NSNT_ERR_LENGTH, index, NSNT_WARN_NONE);
        }
        if (!(Lh > 0.0f) && !(Lh < 0.0f)) {
            return nsnt_check_make(NSNT_ERR_A1_ZERO_OFFSET, index, NSNT_WARN_NONE);
        }
        if (Lh < 0.0f) {
            if (-Lh >= L) {
                return nsnt_check_make(NSNT_ERR_A3_OFFSET_TOO_LONG, index, NSNT_WARN_NONE);
            }
            ++n_negative;
        } else {
            ++n_positive;
        }
    }
    if (n_positive > 0u && n_negative > 0u) {
        warnings |= NSNT_WARN_A2_MIXED_SIGNS;
    }
    return nsnt_check_make(NSNT_OK, 0u, warnings);
}

nsnt_check_t nsnt_tractor_check(const nsnt_tractor_t *tractor)
{
    if (tractor == NULL) {
        return nsnt_check_make(NSNT_ERR_NULL, 0u, NSNT_WARN_NONE);
    }
    if (!nsnt_isfinite(tractor->wheel_radius_m) || !nsnt_isfinite(tractor->track_width_m) ||
        !nsnt_isfinite(tractor->max_wheel_speed_radps)) {
        return nsnt_check_make(NSNT_ERR_NONFINITE, 0u, NSNT_WARN_NONE);
    }
    if (!(tractor->wheel_radius_m > 0.0f) || !(tractor->track_width_m > 0.0f) ||
        tractor->max_wheel_speed_radps < 0.0f) {
        return nsnt_check_make(NSNT_ERR_TRACTOR, 0u, NSNT_WARN_NONE);
    }
    return nsnt_check_make(NSNT_OK, 0u, NSNT_WARN_NONE);
}

nsnt_check_t nsnt_tractor_check_limited(const nsnt_tractor_t *tractor)
{
    const nsnt_check_t c = nsnt_tractor_check(tractor);
    if (c.status == NSNT_OK && !(tractor->max_wheel_speed_radps > 0.0f)) {
        return nsnt_check_make(NSNT_ERR_NO_WHEEL_LIMIT, 0u, NSNT_WARN_NONE);
    }
    return c;
}

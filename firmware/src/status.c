/* status.c - text for status codes (used by hosts and by telemetry decoders). */
#include "nsnt/status.h"

const char *nsnt_status_str(nsnt_status_t status)
{
    switch (status) {
    case NSNT_OK:
        return "ok";
    case NSNT_ERR_NULL:
        return "required pointer is NULL";
    case NSNT_ERR_NONFINITE:
        return "value is NaN or infinite";
    case NSNT_ERR_N_RANGE:
        return "number of trailers outside 1..NSNT_MAX_TRAILERS";
    case NSNT_ERR_LENGTH:
        return "trailer length L must be > 0";
    case NSNT_ERR_A1_ZERO_OFFSET:
        return "hitching offset Lh is 0 (assumption A1: J_i^-1 must exist)";
    case NSNT_ERR_A3_OFFSET_TOO_LONG:
        return "negative hitching offset with |Lh| >= L (assumption A3)";
    case NSNT_ERR_TRACTOR:
        return "tractor needs wheel_radius > 0, track_width > 0, max_wheel_speed >= 0";
    case NSNT_ERR_RATE:
        return "control rate must be > 0";
    case NSNT_ERR_GAIN:
        return "outer-loop gain must be finite and > 0";
    case NSNT_ERR_LAW:
        return "unknown outer-loop law";
    case NSNT_ERR_REF_PARAM:
        return "reference parameter out of range";
    case NSNT_ERR_REF_SPEED_ZERO:
        return "reference speed vanishes (condition C2)";
    case NSNT_ERR_SENSOR:
        return "sensor reading missing or not finite";
    case NSNT_ERR_NOT_INITIALISED:
        return "control task not initialised";
    case NSNT_ERR_NO_DATA:
        return "no new sample";
    case NSNT_ERR_NO_FIX:
        return "waiting for the first camera fix";
    case NSNT_ERR_CAMERA_SILENT:
        return "camera silent too long: controlled stop";
    case NSNT_ERR_WHEEL_PI:
        return "wheel PI needs finite gains kp > 0, ki >= 0, output limit > 0, period > 0";
    case NSNT_ERR_ESTIMATOR:
        return "estimator needs gains in (0, 1], gates > 0, gate growth >= 0, silence timeout > 0";
    case NSNT_ERR_STOP_RAMP:
        return "stop ramp duration must be finite and > 0";
    case NSNT_ERR_CLOCK_STEP:
        return "HAL clock stepped: it did not advance one control period (+- half a period)";
    case NSNT_ERR_ESTIMATE_NONFINITE:
        return "pose estimate not finite: waiting for the next camera fix";
    case NSNT_ERR_SCALE_OVERFLOW:
        return "velocity scaling overflowed: a wheel speed over max_wheel_speed is not a finite float";
    case NSNT_ERR_JOINT_LIMIT_CFG:
        return "joint limit must be 0 (none) or in (0, pi]";
    case NSNT_ERR_JOINT_LIMIT:
        return "a joint angle reached its joint limit: controlled stop";
    case NSNT_ERR_NO_WHEEL_LIMIT:
        return "a vehicle needs max_wheel_speed > 0 (0, no limit, is for the ideal SIL only)";
    case NSNT_ERR_Q_RANGE:
        return "a configuration value does not fit the fixed-point core's formats (docs/fixed-point.md)";
    case NSNT_ERR_Q_SATURATED:
        return "a fixed-point stage saturated: the command is zero";
    case NSNT_ERR_CORE_UNAVAILABLE:
        return "the numeric core asked for is not built into this firmware";
    case NSNT_STATUS_COUNT:
        break;
    }
    return "unknown status";
}

nsnt_check_t nsnt_check_make(nsnt_status_t status, uint16_t trailer_index, uint16_t warnings)
{
    nsnt_check_t c;
    c.status = status;
    c.trailer_index = trailer_index;
    c.warnings = warnings;
    return c;
}

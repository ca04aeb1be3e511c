/*
 * codec.c - encode and decode of the CAN message set (nsnt/can/codec.h).
 */
#include "nsnt/can/codec.h"

#include <stddef.h>

#include "nsnt/mathf.h"

#define CRC8_POLY  0x1Du
#define CRC8_INIT  0xFFu
#define CRC8_XOR   0xFFu
#define BYTE_BITS  8u
#define FRAME_BITS (NSNT_CAN_MAX_DLC * BYTE_BITS)

static nsnt_can_result_t result(nsnt_can_error_t error, uint16_t signal)
{
    nsnt_can_result_t r;
    r.error = error;
    r.signal = signal;
    return r;
}

void nsnt_can_rx_state_init(nsnt_can_rx_state_t *state)
{
    uint16_t i;
    if (state == NULL) {
        return;
    }
    for (i = 0u; i < NSNT_CAN_MESSAGE_COUNT; ++i) {
        state->synced[i] = 0;
        state->last_counter[i] = 0u;
        state->resync_pending[i] = 0;
        state->resync_counter[i] = 0u;
    }
    state->rejected_crc = 0u;
    state->rejected_counter = 0u;
    state->rejected_range = 0u;
    state->rejected_format = 0u;
}

uint16_t nsnt_can_crc8_update(uint16_t crc, const uint16_t *bytes, uint16_t n)
{
    uint16_t i;
    uint16_t b;
    for (i = 0u; i < n; ++i) {
        crc = (uint16_t)((crc ^ bytes[i]) & NSNT_CAN_BYTE_MAX);
        for (b = 0u; b < BYTE_BITS; ++b) {
            if ((crc & 0x80u) != 0u) {
                crc = (uint16_t)((((uint32_t)crc << 1) ^ CRC8_POLY) & NSNT_CAN_BYTE_MAX);
            } else {
                crc = (uint16_t)(((uint32_t)crc << 1) & NSNT_CAN_BYTE_MAX);
            }
        }
    }
    return crc;
}

uint16_t nsnt_can_frame_crc(uint32_t id, const uint16_t data[NSNT_CAN_MAX_DLC])
{
    uint16_t id_bytes[2];
    uint16_t crc;
    id_bytes[0] = (uint16_t)(id & NSNT_CAN_BYTE_MAX);
    id_bytes[1] = (uint16_t)((id >> BYTE_BITS) & NSNT_CAN_BYTE_MAX);
    crc = nsnt_can_crc8_update(CRC8_INIT, id_bytes, 2u);
    crc = nsnt_can_crc8_update(crc, &data[1], (uint16_t)(NSNT_CAN_MAX_DLC - 1u));
    return (uint16_t)(crc ^ CRC8_XOR);
}

int16_t nsnt_can_message_index(uint32_t id)
{
    uint16_t i;
    for (i = 0u; i < NSNT_CAN_MESSAGE_COUNT; ++i) {
        if (nsnt_can_messages[i].id == id) {
            return (int16_t)i;
        }
    }
    return -1;
}

/* Returns the bit pattern of a signal (bits start..start+length-1, little-endian). */
static uint32_t get_bits(const uint16_t data[NSNT_CAN_MAX_DLC], uint16_t start, uint16_t length)
{
    uint32_t v = 0u;
    uint16_t i;
    for (i = 0u; i < length; ++i) {
        uint16_t bit = (uint16_t)(start + i);
        if ((((uint32_t)data[bit / BYTE_BITS] >> (bit % BYTE_BITS)) & 1u) != 0u) {
            v |= (uint32_t)1u << i;
        }
    }
    return v;
}

/* Writes the low length bits of v at bits start.. of data. */
static void put_bits(uint16_t data[NSNT_CAN_MAX_DLC], uint16_t start, uint16_t length, uint32_t v)
{
    uint16_t i;
    for (i = 0u; i < length; ++i) {
        uint16_t bit = (uint16_t)(start + i);
        uint16_t mask = (uint16_t)(1u << (bit % BYTE_BITS));
        if (((v >> i) & 1u) != 0u) {
            data[bit / BYTE_BITS] = (uint16_t)(data[bit / BYTE_BITS] | mask);
        } else {
            data[bit / BYTE_BITS] = (uint16_t)(data[bit / BYTE_BITS] & (uint16_t)~mask);
        }
    }
}

/* Returns the raw value of a bit pattern (sign-extended for a signed signal). */
static int64_t raw_of_bits(const nsnt_can_signal_t *s, uint32_t bits)
{
    int64_t v = (int64_t)bits;
    if (s->is_signed != 0 && s->length > 0u && ((bits >> (s->length - 1u)) & 1u) != 0u) {
        v -= (int64_t)1 << s->length;
    }
    return v;
}

/* Returns the bit pattern of a raw value (two's complement in length bits). */
static uint32_t bits_of_raw(const nsnt_can_signal_t *s, int64_t raw)
{
    uint64_t mask = ((uint64_t)1u << s->length) - 1u;
    return (uint32_t)((uint64_t)raw & mask);
}

/* Returns 1 if signal i of m travels in a frame whose multiplexer is mux. */
static int16_t signal_present(const nsnt_can_message_t *m, uint16_t i, int64_t mux)
{
    int16_t sel = m->signals[i].mux_value;
    return (int16_t)(sel == NSNT_CAN_MUX_ALWAYS || (int64_t)sel == mux);
}

/* Returns 1 if the multiplexer value mux selects at least one signal of m. */
static int16_t mux_known(const nsnt_can_message_t *m, int64_t mux)
{
    uint16_t i;
    for (i = 0u; i < m->n_signals; ++i) {
        if (m->signals[i].mux_value != NSNT_CAN_MUX_ALWAYS && (int64_t)m->signals[i].mux_value == mux) {
            return 1;
        }
    }
    return 0;
}

static int16_t in_range(const nsnt_can_signal_t *s, int64_t raw)
{
    return (int16_t)(raw >= s->raw_min && raw <= s->raw_max);
}

nsnt_can_result_t nsnt_can_encode(const nsnt_can_values_t *v, nsnt_can_frame_t *out)
{
    const nsnt_can_message_t *m;
    nsnt_can_frame_t f;
    int64_t mux = 0;
    uint16_t i;
    if (v == NULL || out == NULL) {
        return result(NSNT_CAN_ERR_NULL, NSNT_CAN_NO_SIGNAL);
    }
    if (v->message >= NSNT_CAN_MESSAGE_COUNT) {
        return result(NSNT_CAN_ERR_MESSAGE, NSNT_CAN_NO_SIGNAL);
    }
    m = &nsnt_can_messages[v->message];
    if (m->mux_signal >= 0) {
        mux = v->raw[m->mux_signal];
        if (!in_range(&m->signals[m->mux_signal], mux)) {
            return result(NSNT_CAN_ERR_RANGE, (uint16_t)m->mux_signal);
        }
        if (!mux_known(m, mux)) {
            return result(NSNT_CAN_ERR_MUX, (uint16_t)m->mux_signal);
        }
    }
    f.id = m->id;
    f.extended = 0;
    f.dlc = m->dlc;
    for (i = 0u; i < NSNT_CAN_MAX_DLC; ++i) {
        f.data[i] = 0u;
    }
    for (i = 0u; i < m->n_signals; ++i) {
        const nsnt_can_signal_t *s = &m->signals[i];
        if (i == NSNT_CAN_SIG_CRC || !signal_present(m, i, mux)) {
            continue;
        }
        if (!in_range(s, v->raw[i])) {
            return result(NSNT_CAN_ERR_RANGE, i);
        }
        put_bits(f.data, s->start_bit, s->length, bits_of_raw(s, v->raw[i]));
    }
    put_bits(f.data, m->signals[NSNT_CAN_SIG_CRC].start_bit, m->signals[NSNT_CAN_SIG_CRC].length,
             nsnt_can_frame_crc(f.id, f.data));
    *out = f;
    return result(NSNT_CAN_OK, NSNT_CAN_NO_SIGNAL);
}

/* Counts a refusal in state (if any) and returns it. */
static nsnt_can_result_t refuse(nsnt_can_rx_state_t *state, nsnt_can_error_t error, uint16_t signal)
{
    if (state != NULL) {
        if (error == NSNT_CAN_ERR_CRC) {
            state->rejected_crc = (uint16_t)(state->rejected_crc + 1u);
        } else if (error == NSNT_CAN_ERR_COUNTER_REPEAT || error == NSNT_CAN_ERR_COUNTER_STALE) {
            state->rejected_counter = (uint16_t)(state->rejected_counter + 1u);
        } else if (error == NSNT_CAN_ERR_RANGE || error == NSNT_CAN_ERR_MUX) {
            state->rejected_range = (uint16_t)(state->rejected_range + 1u);
        } else {
            state->rejected_format = (uint16_t)(state->rejected_format + 1u);
        }
    }
    return result(error, signal);
}

nsnt_can_result_t nsnt_can_decode(const nsnt_can_frame_t *f, nsnt_can_rx_state_t *state, nsnt_can_values_t *out)
{
    const nsnt_can_message_t *m;
    nsnt_can_values_t v;
    int16_t index;
    int64_t mux = 0;
    uint16_t i;
    if (f == NULL || out == NULL) {
        return refuse(state, NSNT_CAN_ERR_NULL, NSNT_CAN_NO_SIGNAL);
    }
    if (f->extended != 0) {
        return refuse(state, NSNT_CAN_ERR_EXTENDED_ID, NSNT_CAN_NO_SIGNAL);
    }
    index = (f->id <= NSNT_CAN_STD_ID_MAX) ? nsnt_can_message_index(f->id) : (int16_t)-1;
    if (index < 0) {
        return refuse(state, NSNT_CAN_ERR_UNKNOWN_ID, NSNT_CAN_NO_SIGNAL);
    }
    m = &nsnt_can_messages[index];
    if (m->is_command != 0 && state == NULL) {
        return refuse(state, NSNT_CAN_ERR_NULL, NSNT_CAN_SIG_COUNTER);
    }
    if (f->dlc != m->dlc) {
        return refuse(state, NSNT_CAN_ERR_DLC, NSNT_CAN_NO_SIGNAL);
    }
    for (i = 0u; i < NSNT_CAN_MAX_DLC; ++i) {
        if (f->data[i] > NSNT_CAN_BYTE_MAX) {
            return refuse(state, NSNT_CAN_ERR_BYTE, NSNT_CAN_NO_SIGNAL);
        }
    }
    if (f->data[0] != nsnt_can_frame_crc(f->id, f->data)) {
        return refuse(state, NSNT_CAN_ERR_CRC, NSNT_CAN_SIG_CRC);
    }
    v.message = (uint16_t)index;
    v.present = 0u;
    for (i = 0u; i < NSNT_CAN_MAX_SIGNALS; ++i) {
        v.raw[i] = 0;
    }
    if (m->mux_signal >= 0) {
        const nsnt_can_signal_t *s = &m->signals[m->mux_signal];
        mux = raw_of_bits(s, get_bits(f->data, s->start_bit, s->length));
        if (!in_range(s, mux)) {
            return refuse(state, NSNT_CAN_ERR_RANGE, (uint16_t)m->mux_signal);
        }
        if (!mux_known(m, mux)) {
            return refuse(state, NSNT_CAN_ERR_MUX, (uint16_t)m->mux_signal);
        }
    }
    for (i = 0u; i < m->n_signals; ++i) {
        const nsnt_can_signal_t *s = &m->signals[i];
        if (!signal_present(m, i, mux)) {
            continue;
        }
        v.raw[i] = raw_of_bits(s, get_bits(f->data, s->start_bit, s->length));
        if (!in_range(s, v.raw[i])) {
            return refuse(state, NSNT_CAN_ERR_RANGE, i);
        }
        v.present |= (uint32_t)1u << i;
    }
    if (state != NULL) {
        uint16_t counter = (uint16_t)v.raw[NSNT_CAN_SIG_COUNTER];
        if (state->synced[index] != 0) {
            uint16_t step =
                (uint16_t)((counter + NSNT_CAN_COUNTER_MODULO - state->last_counter[index]) % NSNT_CAN_COUNTER_MODULO);
            if (step == 0u) {
                return refuse(state, NSNT_CAN_ERR_COUNTER_REPEAT, NSNT_CAN_SIG_COUNTER);
            }
            if (step > NSNT_CAN_COUNTER_WINDOW) {
                /* A periodic message that lost more frames than the window
                 * takes would stay locked out for a whole counter cycle: two
                 * frames in sequence, the stale one and the next, re-sync it.
                 * A command never re-syncs (its sender steps the counter one
                 * per command: a jump there is a replay or a stale sender). */
                const int16_t resync =
                    (int16_t)(m->is_command == 0 && state->resync_pending[index] != 0 &&
                              counter == (uint16_t)((state->resync_counter[index] + 1u) % NSNT_CAN_COUNTER_MODULO));
                if (!resync) {
                    state->resync_pending[index] = (int16_t)(m->is_command == 0);
                    state->resync_counter[index] = counter;
                    return refuse(state, NSNT_CAN_ERR_COUNTER_STALE, NSNT_CAN_SIG_COUNTER);
                }
            }
        }
        state->synced[index] = 1;
        state->last_counter[index] = counter;
        state->resync_pending[index] = 0;
    }
    *out = v;
    return result(NSNT_CAN_OK, NSNT_CAN_NO_SIGNAL);
}

float nsnt_can_to_phys(const nsnt_can_signal_t *s, int64_t raw)
{
    return (float)raw * s->factor + s->offset;
}

nsnt_can_error_t nsnt_can_from_phys(const nsnt_can_signal_t *s, float value, int64_t *raw)
{
    float x;
    int64_t r;
    if (s == NULL || raw == NULL) {
        return NSNT_CAN_ERR_NULL;
    }
    if (!nsnt_isfinite(value)) {
        return NSNT_CAN_ERR_NONFINITE;
    }
    x = (value - s->offset) / s->factor;
    /* beyond the widest raw range (32 bits): out of range, and no overflow in the conversion */
    if (x > 4.3e9f || x < -4.3e9f) {
        return NSNT_CAN_ERR_RANGE;
    }
    r = (x >= 0.0f) ? (int64_t)(x + 0.5f) : -(int64_t)(-x + 0.5f);
    if (!in_range(s, r)) {
        return NSNT_CAN_ERR_RANGE;
    }
    *raw = r;
    return NSNT_CAN_OK;
}

const char *nsnt_can_error_str(nsnt_can_error_t error)
{
    switch (error) {
    case NSNT_CAN_OK:
        return "ok";
    case NSNT_CAN_ERR_NULL:
        return "a required pointer was NULL (a command needs a counter state)";
    case NSNT_CAN_ERR_EXTENDED_ID:
        return "29-bit identifier (the message set uses 11-bit identifiers)";
    case NSNT_CAN_ERR_UNKNOWN_ID:
        return "unknown identifier";
    case NSNT_CAN_ERR_DLC:
        return "wrong data length (DLC)";
    case NSNT_CAN_ERR_BYTE:
        return "a data cell holds more than 8 bits";
    case NSNT_CAN_ERR_CRC:
        return "CRC mismatch";
    case NSNT_CAN_ERR_MUX:
        return "multiplexer value selects no signal group";
    case NSNT_CAN_ERR_RANGE:
        return "signal out of range";
    case NSNT_CAN_ERR_COUNTER_REPEAT:
        return "counter repeated (replayed frame)";
    case NSNT_CAN_ERR_COUNTER_STALE:
        return "counter outside the window (stale or replayed frame)";
    case NSNT_CAN_ERR_MESSAGE:
        return "no message with this index";
    case NSNT_CAN_ERR_NONFINITE:
        return "physical value is NaN or infinite";
    case NSNT_CAN_ERROR_COUNT:
        break;
    }
    return "unknown CAN codec error";
}

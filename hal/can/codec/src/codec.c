/*
 * codec.c - encode and decode of the CAN message set (nsnt/can/codec.h).
 */
#include "nsnt/can/codec.h"

#include <stddef.h>

#include "nsnt/mathf.h"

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
    /* Entry i: the CRC-8 register (polynomial 0x1D, most significant bit first)
     * after the eight bits of i, from zero. One look-up per byte gives the
     * register the eight shifts of the bitwise definition give; 256 words of
     * const data (flash on the C28x). The codec test checks every entry
     * against the bitwise definition. */
    static const uint16_t crc8_table[256] = {
        0x00u, 0x1Du, 0x3Au, 0x27u, 0x74u, 0x69u, 0x4Eu, 0x53u, 0xE8u, 0xF5u, 0xD2u, 0xCFu, 0x9Cu, 0x81u, 0xA6u, 0xBBu,
        0xCDu, 0xD0u, 0xF7u, 0xEAu, 0xB9u, 0xA4u, 0x83u, 0x9Eu, 0x25u, 0x38u, 0x1Fu, 0x02u, 0x51u, 0x4Cu, 0x6Bu, 0x76u,
        0x87u, 0x9Au, 0xBDu, 0xA0u, 0xF3u, 0xEEu, 0xC9u, 0xD4u, 0x6Fu, 0x72u, 0x55u, 0x48u, 0x1Bu, 0x06u, 0x21u, 0x3Cu,
        0x4Au, 0x57u, 0x70u, 0x6Du, 0x3Eu, 0x23u, 0x04u, 0x19u, 0xA2u, 0xBFu, 0x98u, 0x85u, 0xD6u, 0xCBu, 0xECu, 0xF1u,
        0x13u, 0x0Eu, 0x29u, 0x34u, 0x67u, 0x7Au, 0x5Du, 0x40u, 0xFBu, 0xE6u, 0xC1u, 0xDCu, 0x8Fu, 0x92u, 0xB5u, 0xA8u,
        0xDEu, 0xC3u, 0xE4u, 0xF9u, 0xAAu, 0xB7u, 0x90u, 0x8Du, 0x36u, 0x2Bu, 0x0Cu, 0x11u, 0x42u, 0x5Fu, 0x78u, 0x65u,
        0x94u, 0x89u, 0xAEu, 0xB3u, 0xE0u, 0xFDu, 0xDAu, 0xC7u, 0x7Cu, 0x61u, 0x46u, 0x5Bu, 0x08u, 0x15u, 0x32u, 0x2Fu,
        0x59u, 0x44u, 0x63u, 0x7Eu, 0x2Du, 0x30u, 0x17u, 0x0Au, 0xB1u, 0xACu, 0x8Bu, 0x96u, 0xC5u, 0xD8u, 0xFFu, 0xE2u,
        0x26u, 0x3Bu, 0x1Cu, 0x01u, 0x52u, 0x4Fu, 0x68u, 0x75u, 0xCEu, 0xD3u, 0xF4u, 0xE9u, 0xBAu, 0xA7u, 0x80u, 0x9Du,
        0xEBu, 0xF6u, 0xD1u, 0xCCu, 0x9Fu, 0x82u, 0xA5u, 0xB8u, 0x03u, 0x1Eu, 0x39u, 0x24u, 0x77u, 0x6Au, 0x4Du, 0x50u,
        0xA1u, 0xBCu, 0x9Bu, 0x86u, 0xD5u, 0xC8u, 0xEFu, 0xF2u, 0x49u, 0x54u, 0x73u, 0x6Eu, 0x3Du, 0x20u, 0x07u, 0x1Au,
        0x6Cu, 0x71u, 0x56u, 0x4Bu, 0x18u, 0x05u, 0x22u, 0x3Fu, 0x84u, 0x99u, 0xBEu, 0xA3u, 0xF0u, 0xEDu, 0xCAu, 0xD7u,
        0x35u, 0x28u, 0x0Fu, 0x12u, 0x41u, 0x5Cu, 0x7Bu, 0x66u, 0xDDu, 0xC0u, 0xE7u, 0xFAu, 0xA9u, 0xB4u, 0x93u, 0x8Eu,
        0xF8u, 0xE5u, 0xC2u, 0xDFu, 0x8Cu, 0x91u, 0xB6u, 0xABu, 0x10u, 0x0Du, 0x2Au, 0x37u, 0x64u, 0x79u, 0x5Eu, 0x43u,
        0xB2u, 0xAFu, 0x88u, 0x95u, 0xC6u, 0xDBu, 0xFCu, 0xE1u, 0x5Au, 0x47u, 0x60u, 0x7Du, 0x2Eu, 0x33u, 0x14u, 0x09u,
        0x7Fu, 0x62u, 0x45u, 0x58u, 0x0Bu, 0x16u, 0x31u, 0x2Cu, 0x97u, 0x8Au, 0xADu, 0xB0u, 0xE3u, 0xFEu, 0xD9u, 0xC4u};
    uint16_t i;
    for (i = 0u; i < n; ++i) {
        crc = crc8_table[(crc ^ bytes[i]) & NSNT_CAN_BYTE_MAX];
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

/* The share of a signal's bits that one cell holds: bits shift..shift+take-1
 * of data[cell]; low has the take low bits set. */
typedef struct {
    uint16_t cell;
    uint16_t shift;
    uint16_t take;
    uint32_t low;
} cell_share_t;

/* Returns the share of the cell that holds bit start+done of a signal of
 * length bits (done < length): up to the cell's end or the signal's. */
static cell_share_t cell_share(uint16_t start, uint16_t done, uint16_t length)
{
    cell_share_t c;
    const uint16_t bit = (uint16_t)(start + done);
    const uint16_t left = (uint16_t)(length - done);
    c.cell = (uint16_t)(bit / BYTE_BITS);
    c.shift = (uint16_t)(bit % BYTE_BITS);
    c.take = (uint16_t)(BYTE_BITS - c.shift);
    if (left < c.take) {
        c.take = left;
    }
    c.low = ((uint32_t)1u << c.take) - 1u;
    return c;
}

/* Returns the bit pattern of a signal (bits start..start+length-1,
 * little-endian), a cell's share at a time. */
static uint32_t get_bits(const uint16_t data[NSNT_CAN_MAX_DLC], uint16_t start, uint16_t length)
{
    uint32_t v = 0u;
    uint16_t done = 0u; /* bits of v filled */
    while (done < length) {
        const cell_share_t c = cell_share(start, done, length);
        const uint32_t bits = (uint32_t)data[c.cell] >> c.shift;
        const uint32_t chunk = bits & c.low;
        v |= chunk << done;
        done = (uint16_t)(done + c.take);
    }
    return v;
}

/* Writes the low length bits of v at bits start.. of data, a cell's share at
 * a time; the other bits of each cell keep their values. */
static void put_bits(uint16_t data[NSNT_CAN_MAX_DLC], uint16_t start, uint16_t length, uint32_t v)
{
    uint16_t done = 0u; /* bits of v written */
    while (done < length) {
        const cell_share_t c = cell_share(start, done, length);
        const uint32_t mask = c.low << c.shift;
        const uint32_t part = v >> done;
        const uint32_t chunk = (part << c.shift) & mask;
        const uint32_t kept = (uint32_t)data[c.cell] & ~mask;
        data[c.cell] = (uint16_t)(kept | chunk);
        done = (uint16_t)(done + c.take);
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

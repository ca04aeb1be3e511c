/*
 * nsnt/can/codec.h - the CAN message set of hal/can/nsnt.dbc, encoded and
 * decoded for the firmware (portable C99 for the C28x and the host).
 *
 * A frame carries its bytes in 16-bit cells, each holding 0..255 (the C28x
 * has no 8-bit type). Signals are little-endian (Intel): bit b of the frame
 * is bit b % 8 of data[b / 8]. A signal travels as its raw integer; the
 * physical value is raw * factor + offset (nsnt_can_to_phys).
 *
 * Every message starts with crc (byte 0) and counter (bits 8..11):
 *  - crc: CRC-8 SAE J1850 (polynomial 0x1D, initial value 0xFF, final XOR
 *    0xFF, no reflection) over the identifier's low byte, its high byte
 *    (bits 10..8) and data bytes 1..7, in that order;
 *  - counter: 4-bit rolling, +1 (mod 16) per frame of that message sent. A
 *    receiver that keeps a state accepts a counter 1..NSNT_CAN_COUNTER_WINDOW
 *    ahead of the last accepted one, refuses a repeat (replay) and a jump
 *    further ahead (stale or replayed frame); the first frame after init
 *    sets the state. Command messages (sent on event) are decoded only with
 *    a state.
 *
 * Decoding is strict: identifier (11-bit, known), DLC, every cell 0..255,
 * CRC, multiplexer value, the range of every present signal (the DBC's
 * minimum and maximum), then the counter. The result names the error and the
 * signal at fault; the output is written only when everything passed, and
 * the counter state only moves on an accepted frame.
 */
#ifndef NSNT_CAN_CODEC_H
#define NSNT_CAN_CODEC_H

#include <stdint.h>

#include "nsnt/can/messages.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NSNT_CAN_MAX_DLC        8u
#define NSNT_CAN_BYTE_MAX       255u
#define NSNT_CAN_STD_ID_MAX     0x7FFu
#define NSNT_CAN_COUNTER_MODULO 16u
#define NSNT_CAN_COUNTER_WINDOW 3u /* accepted counter steps: 1..3 (up to two frames lost) */
#define NSNT_CAN_MUX_ALWAYS     (-1)
#define NSNT_CAN_NO_SIGNAL      UINT16_MAX

/* A classic CAN frame, portable (no backend type). */
typedef struct {
    uint32_t id;                     /* 11-bit standard or 29-bit extended identifier */
    int16_t extended;                /* 1 = 29-bit */
    uint16_t dlc;                    /* 0..8 */
    uint16_t data[NSNT_CAN_MAX_DLC]; /* bytes, each 0..255 */
} nsnt_can_frame_t;

/* Which node sends a message. */
typedef enum {
    NSNT_CAN_NODE_PC = 0,
    NSNT_CAN_NODE_DSP = 1
} nsnt_can_node_t;

/* One signal of a message, as the DBC declares it. */
typedef struct {
    const char *name;
    uint16_t start_bit;     /* 0..63, little-endian */
    uint16_t length;        /* 1..32 bits */
    int16_t is_signed;      /* 1: two's complement */
    int16_t is_multiplexer; /* 1: this signal selects the group of the others */
    int16_t mux_value;      /* present only when the multiplexer has this value; NSNT_CAN_MUX_ALWAYS */
    float factor;           /* physical = raw * factor + offset */
    float offset;
    int64_t raw_min; /* the DBC's minimum and maximum, in raw units */
    int64_t raw_max;
} nsnt_can_signal_t;

/* One message of the set. */
typedef struct {
    const char *name;
    uint32_t id; /* 11-bit identifier */
    uint16_t dlc;
    nsnt_can_node_t sender;
    uint16_t period_ms; /* 0: sent on event */
    int16_t is_command; /* 1: decoded only with a counter state */
    int16_t mux_signal; /* index of the multiplexer signal, -1 if none */
    uint16_t n_signals;
    const nsnt_can_signal_t *signals; /* [0] crc, [1] counter */
} nsnt_can_message_t;

/* The message set, in the order of nsnt_can_message_index_t (generated from the DBC). */
extern const nsnt_can_message_t nsnt_can_messages[NSNT_CAN_MESSAGE_COUNT];

/* The values of one message: raw[i] is signal i of the message. */
typedef struct {
    uint16_t message;                  /* nsnt_can_message_index_t */
    uint32_t present;                  /* decode: bit i set if signal i was in the frame */
    int64_t raw[NSNT_CAN_MAX_SIGNALS]; /* raw values; crc is filled by encode */
} nsnt_can_values_t;

typedef enum {
    NSNT_CAN_OK = 0,
    NSNT_CAN_ERR_NULL = 1,           /* a required pointer was NULL (or a command without a counter state) */
    NSNT_CAN_ERR_EXTENDED_ID = 2,    /* a 29-bit identifier: the set uses 11-bit ones */
    NSNT_CAN_ERR_UNKNOWN_ID = 3,     /* no message has this identifier */
    NSNT_CAN_ERR_DLC = 4,            /* the length is not the message's */
    NSNT_CAN_ERR_BYTE = 5,           /* a data cell holds more than 8 bits */
    NSNT_CAN_ERR_CRC = 6,            /* the CRC does not match */
    NSNT_CAN_ERR_MUX = 7,            /* the multiplexer selects no group */
    NSNT_CAN_ERR_RANGE = 8,          /* a signal outside its range (the result names it) */
    NSNT_CAN_ERR_COUNTER_REPEAT = 9, /* the counter did not move: a replayed frame */
    NSNT_CAN_ERR_COUNTER_STALE = 10, /* the counter jumped beyond the window: stale or replayed */
    NSNT_CAN_ERR_MESSAGE = 11,       /* encode: no message with this index */
    NSNT_CAN_ERR_NONFINITE = 12,     /* a physical value is NaN or infinite */
    NSNT_CAN_ERROR_COUNT = 13
} nsnt_can_error_t;

/* What a codec call did: the error and the signal at fault (NSNT_CAN_NO_SIGNAL if none). */
typedef struct {
    nsnt_can_error_t error;
    uint16_t signal;
} nsnt_can_result_t;

/* Counter state of a receiver, and what it refused (each count wraps at 2^16). */
typedef struct {
    int16_t synced[NSNT_CAN_MESSAGE_COUNT];
    uint16_t last_counter[NSNT_CAN_MESSAGE_COUNT];
    /* Periodic messages only: 1 after a frame refused as stale, whose
     * counter is then resync_counter; the next frame one after it re-syncs. */
    int16_t resync_pending[NSNT_CAN_MESSAGE_COUNT];
    uint16_t resync_counter[NSNT_CAN_MESSAGE_COUNT];
    uint16_t rejected_crc;     /* NSNT_CAN_ERR_CRC */
    uint16_t rejected_counter; /* NSNT_CAN_ERR_COUNTER_* */
    uint16_t rejected_range;   /* NSNT_CAN_ERR_RANGE, NSNT_CAN_ERR_MUX */
    uint16_t rejected_format;  /* identifier, DLC, cells, missing state */
} nsnt_can_rx_state_t;

/* Clears a receiver's counter state and its refusal counts. */
void nsnt_can_rx_state_init(nsnt_can_rx_state_t *state);

/* Returns the CRC-8 SAE J1850 of n bytes (each 0..255), continuing from crc
 * (start with 0xFF; the final XOR is the caller's: see nsnt_can_frame_crc). */
uint16_t nsnt_can_crc8_update(uint16_t crc, const uint16_t *bytes, uint16_t n);

/* Returns the crc signal of a frame with identifier id and data[0..7]. */
uint16_t nsnt_can_frame_crc(uint32_t id, const uint16_t data[NSNT_CAN_MAX_DLC]);

/* Returns the index of the message with identifier id, or -1. */
int16_t nsnt_can_message_index(uint32_t id);

/* Encodes v (counter in raw[NSNT_CAN_SIG_COUNTER]; the crc is computed) into
 * *out. Every signal of the selected group is range-checked; *out is written
 * only on NSNT_CAN_OK. */
nsnt_can_result_t nsnt_can_encode(const nsnt_can_values_t *v, nsnt_can_frame_t *out);

/* Decodes f into *out (see the top of this file). state may be NULL for a
 * periodic message (no counter check); a command needs one. */
nsnt_can_result_t nsnt_can_decode(const nsnt_can_frame_t *f, nsnt_can_rx_state_t *state, nsnt_can_values_t *out);

/* Returns the physical value of a raw value of signal s. */
float nsnt_can_to_phys(const nsnt_can_signal_t *s, int64_t raw);

/* Writes the raw value nearest to the physical value of s into *raw, if it
 * is finite and within the signal's range. */
nsnt_can_error_t nsnt_can_from_phys(const nsnt_can_signal_t *s, float value, int64_t *raw);

/* Returns a short static English description of an error code. */
const char *nsnt_can_error_str(nsnt_can_error_t error);

#ifdef __cplusplus
}
#endif

#endif /* NSNT_CAN_CODEC_H */

/* pil_wire.h - the processor-in-the-loop protocol between nsnt-sim (host) and
 * the control task on the emulated MCU (nsnt_pil_m4f.elf), declared once and
 * compiled into both ends (docs/pil.md).
 *
 * A frame is a 12-byte header, a payload and a checksum, every number
 * little-endian (floats as their IEEE-754 single bits):
 *   u16 magic 0x4C50 ("PL" on the wire), u16 type (pil_frame_type_t),
 *   u32 sequence number, u32 payload length, payload,
 *   u32 FNV-1a of header and payload.
 * The host sends CONFIG once and the target answers READY; then for each
 * period the host sends INPUTS with the period's sequence number and the
 * target answers OUTPUTS with the same number; END stops the target. The
 * target sends ERROR (a text payload) instead when a frame is bad. Records
 * are written field by field (never a struct dump), so the two ends need not
 * share a memory layout; pil_wire.c declares each record's field order once
 * for both directions. */
#ifndef NSNT_PIL_WIRE_H
#define NSNT_PIL_WIRE_H

#include <stdint.h>

#include "nsnt/controller.h"
#include "nsnt/fixed/core.h"
#include "nsnt/telemetry.h"

#ifdef __cplusplus
extern "C" {
#endif

#define PIL_WIRE_MAGIC        0x4C50u
#define PIL_WIRE_HEADER_BYTES 12u
#define PIL_WIRE_CHECK_BYTES  4u
/* The most trailers a record carries: the host's largest NSNT_MAX_TRAILERS.
 * A target built for fewer refuses a longer chain in READY. */
#define PIL_WIRE_MAX_TRAILERS 64u
/* Room for the longest payload: CONFIG with PIL_WIRE_MAX_TRAILERS (three
 * floats a trailer and 26 words besides; OUTPUTS has one float a trailer and
 * 32 words besides). */
#define PIL_WIRE_MAX_PAYLOAD (4u * (3u * PIL_WIRE_MAX_TRAILERS + 40u))
#define PIL_WIRE_MAX_FRAME   (PIL_WIRE_HEADER_BYTES + PIL_WIRE_MAX_PAYLOAD + PIL_WIRE_CHECK_BYTES)

typedef enum {
    PIL_FRAME_CONFIG = 1,  /* host -> target: pil_config_t */
    PIL_FRAME_READY = 2,   /* target -> host: pil_ready_t */
    PIL_FRAME_INPUTS = 3,  /* host -> target: pil_inputs_t */
    PIL_FRAME_OUTPUTS = 4, /* target -> host: pil_outputs_t */
    PIL_FRAME_ERROR = 5,   /* target -> host: what was wrong, as text */
    PIL_FRAME_END = 6      /* host -> target: no payload; the target exits 0 */
} pil_frame_type_t;

/* Bits of pil_inputs_t.valid: which readings the HAL reports as measured. */
#define PIL_VALID_JOINTS 0x0001u
#define PIL_VALID_POSE   0x0002u
#define PIL_VALID_WHEELS 0x0004u

/* What the target's task is configured with. */
typedef struct {
    nsnt_controller_cfg_t controller;
    nsnt_core_t core;
} pil_config_t;

/* Where the target's set-up stopped (pil_ready_t.stage). */
typedef enum {
    PIL_STAGE_DONE = 0,     /* the task is initialised: periods may follow */
    PIL_STAGE_TRAILERS = 1, /* the chain is longer than the target's NSNT_MAX_TRAILERS */
    PIL_STAGE_INIT = 2,     /* nsnt_control_task_init refused the configuration */
    PIL_STAGE_CORE = 3      /* nsnt_control_task_use_core refused the core */
} pil_stage_t;

/* The target's answer to CONFIG. */
typedef struct {
    pil_stage_t stage;
    nsnt_check_t check;    /* of init or use_core */
    uint32_t max_trailers; /* the target's NSNT_MAX_TRAILERS */
    uint32_t begin_marker; /* address of the period-begin marker (a cross-check of the image) */
} pil_ready_t;

/* One period's readings, as the HAL hands them to the task. */
typedef struct {
    uint32_t time_us;
    uint16_t valid; /* PIL_VALID_* */
    uint16_t n_beta;
    float beta_rad[NSNT_MAX_TRAILERS];
    nsnt_pose_t q_N;
    float wheel_right_radps, wheel_left_radps;
} pil_inputs_t;

/* One period's results. */
typedef struct {
    nsnt_status_t status;                          /* nsnt_control_task_step's */
    float command_right_radps, command_left_radps; /* last nsnt_hal_write_wheel_speeds */
    nsnt_telemetry_t telemetry;
} pil_outputs_t;

/* A byte buffer being written; overflow is set (and nothing more written)
 * when a value does not fit. */
typedef struct {
    unsigned char *bytes;
    uint32_t capacity;
    uint32_t length;
    int16_t overflow;
} pil_writer_t;

/* A byte buffer being read; short_read is set (and zeros read) past its end. */
typedef struct {
    const unsigned char *bytes;
    uint32_t length;
    uint32_t position;
    int16_t short_read;
} pil_reader_t;

/* FNV-1a (32 bits) of n bytes, continued from hash (start: PIL_FNV_OFFSET). */
#define PIL_FNV_OFFSET 2166136261u
uint32_t pil_fnv1a(uint32_t hash, const unsigned char *bytes, uint32_t n);

/* Returns a writer of a frame's payload into frame (capacity bytes, the
 * header's room kept free). */
pil_writer_t pil_payload_writer(unsigned char *frame, uint32_t capacity);

/* Writes the header and checksum around the payload w holds; returns the
 * frame's length, 0 when w overflowed or the checksum does not fit. */
uint32_t pil_frame_seal(pil_writer_t *w, pil_frame_type_t type, uint32_t sequence);

/* Reads a header: 1 when its magic is right and its payload length at most
 * PIL_WIRE_MAX_PAYLOAD, else 0. */
int16_t pil_frame_header(const unsigned char *header, uint16_t *type, uint32_t *sequence, uint32_t *payload_length);

/* Returns 1 when the checksum after the payload of frame (header included)
 * matches. */
int16_t pil_frame_check(const unsigned char *frame, uint32_t payload_length);

/* Returns a reader of the payload of frame. */
pil_reader_t pil_payload_reader(const unsigned char *frame, uint32_t payload_length);

/* The records. An encoder writes into w; a decoder returns 1 when the
 * payload held exactly one record whose trailer count is in 1..max_trailers
 * and whose enumerations are known, else 0. */
void pil_encode_config(pil_writer_t *w, const pil_config_t *config);
/* Returns the trailer count a CONFIG payload holds (0 when it is too short
 * to hold one), read without decoding: a target built for fewer trailers
 * says so in READY instead of refusing the frame. */
uint16_t pil_config_trailers(const pil_reader_t *r);
int16_t pil_decode_config(pil_reader_t *r, pil_config_t *config, uint32_t max_trailers);
void pil_encode_ready(pil_writer_t *w, const pil_ready_t *ready);
int16_t pil_decode_ready(pil_reader_t *r, pil_ready_t *ready);
void pil_encode_inputs(pil_writer_t *w, const pil_inputs_t *inputs);
int16_t pil_decode_inputs(pil_reader_t *r, pil_inputs_t *inputs, uint32_t max_trailers);
void pil_encode_outputs(pil_writer_t *w, const pil_outputs_t *outputs);
int16_t pil_decode_outputs(pil_reader_t *r, pil_outputs_t *outputs, uint32_t max_trailers);

#ifdef __cplusplus
}
#endif

#endif

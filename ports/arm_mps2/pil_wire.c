/* pil_wire.c - frames and records of the PIL protocol (pil_wire.h). */
#include "pil_wire.h"

#include <stddef.h>

#define FNV_PRIME 16777619u

uint32_t pil_fnv1a(uint32_t hash, const unsigned char *bytes, uint32_t n)
{
    uint32_t i;
    for (i = 0u; i < n; ++i) {
        hash ^= (uint32_t)bytes[i];
        hash *= FNV_PRIME;
    }
    return hash;
}

/* --- little-endian numbers --- */

static void put_u32_at(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v & 0xFFu);
    p[1] = (unsigned char)((v >> 8) & 0xFFu);
    p[2] = (unsigned char)((v >> 16) & 0xFFu);
    p[3] = (unsigned char)((v >> 24) & 0xFFu);
}

static uint32_t get_u32_at(const unsigned char *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static void put_bytes(pil_writer_t *w, uint32_t v, uint32_t n)
{
    uint32_t i;
    if (w->overflow || w->capacity - w->length < n) {
        w->overflow = 1;
        return;
    }
    for (i = 0u; i < n; ++i) {
        w->bytes[w->length + i] = (unsigned char)((v >> (8u * i)) & 0xFFu);
    }
    w->length += n;
}

static uint32_t get_bytes(pil_reader_t *r, uint32_t n)
{
    uint32_t i, v = 0u;
    if (r->short_read || r->length - r->position < n) {
        r->short_read = 1;
        return 0u;
    }
    for (i = 0u; i < n; ++i) {
        v |= (uint32_t)r->bytes[r->position + i] << (8u * i);
    }
    r->position += n;
    return v;
}

/* A float's bits as an unsigned word, through a union: the one place the
 * protocol depends on float being IEEE-754 single precision (both ends are). */
typedef union {
    float f;
    uint32_t u;
} float_bits_t;

/* --- frames --- */

pil_writer_t pil_payload_writer(unsigned char *frame, uint32_t capacity)
{
    pil_writer_t w;
    const uint32_t room = PIL_WIRE_HEADER_BYTES + PIL_WIRE_CHECK_BYTES;
    w.bytes = frame + PIL_WIRE_HEADER_BYTES;
    w.capacity = capacity > room ? capacity - room : 0u;
    w.length = 0u;
    w.overflow = 0;
    return w;
}

uint32_t pil_frame_seal(pil_writer_t *w, pil_frame_type_t type, uint32_t sequence)
{
    unsigned char *frame = w->bytes - PIL_WIRE_HEADER_BYTES;
    uint32_t total;
    if (w->overflow || w->length > PIL_WIRE_MAX_PAYLOAD) {
        return 0u;
    }
    frame[0] = (unsigned char)(PIL_WIRE_MAGIC & 0xFFu);
    frame[1] = (unsigned char)(PIL_WIRE_MAGIC >> 8);
    frame[2] = (unsigned char)((uint32_t)type & 0xFFu);
    frame[3] = (unsigned char)(((uint32_t)type >> 8) & 0xFFu);
    put_u32_at(&frame[4], sequence);
    put_u32_at(&frame[8], w->length);
    total = PIL_WIRE_HEADER_BYTES + w->length;
    put_u32_at(&frame[total], pil_fnv1a(PIL_FNV_OFFSET, frame, total));
    return total + PIL_WIRE_CHECK_BYTES;
}

int16_t pil_frame_header(const unsigned char *header, uint16_t *type, uint32_t *sequence, uint32_t *payload_length)
{
    const uint32_t magic = (uint32_t)header[0] | ((uint32_t)header[1] << 8);
    *type = (uint16_t)((uint32_t)header[2] | ((uint32_t)header[3] << 8));
    *sequence = get_u32_at(&header[4]);
    *payload_length = get_u32_at(&header[8]);
    return (int16_t)(magic == PIL_WIRE_MAGIC && *payload_length <= PIL_WIRE_MAX_PAYLOAD);
}

int16_t pil_frame_check(const unsigned char *frame, uint32_t payload_length)
{
    const uint32_t n = PIL_WIRE_HEADER_BYTES + payload_length;
    return (int16_t)(pil_fnv1a(PIL_FNV_OFFSET, frame, n) == get_u32_at(&frame[n]));
}

pil_reader_t pil_payload_reader(const unsigned char *frame, uint32_t payload_length)
{
    pil_reader_t r;
    r.bytes = frame + PIL_WIRE_HEADER_BYTES;
    r.length = payload_length;
    r.position = 0u;
    r.short_read = 0;
    return r;
}

/* --- records --- */

/* One direction of a record's trip: writing (w set) or reading (r set). Each
 * record's layout is declared once, in its transfer function below, and
 * serves both directions. */
typedef struct {
    pil_writer_t *w;
    pil_reader_t *r;
} transfer_t;

static void x_word(transfer_t *t, uint32_t *v, uint32_t n)
{
    if (t->w != NULL) {
        put_bytes(t->w, *v, n);
    } else {
        *v = get_bytes(t->r, n);
    }
}

static void x_u32(transfer_t *t, uint32_t *v)
{
    x_word(t, v, 4u);
}

static void x_u16(transfer_t *t, uint16_t *v)
{
    uint32_t u = t->w != NULL ? (uint32_t)*v : 0u;
    x_word(t, &u, 2u);
    *v = (uint16_t)u;
}

static void x_i16(transfer_t *t, int16_t *v)
{
    uint16_t u = t->w != NULL ? (uint16_t)*v : 0u;
    x_u16(t, &u);
    *v = (int16_t)u;
}

static void x_i32(transfer_t *t, int32_t *v)
{
    uint32_t u = t->w != NULL ? (uint32_t)*v : 0u;
    x_word(t, &u, 4u);
    *v = (int32_t)u;
}

static void x_f32(transfer_t *t, float *v)
{
    float_bits_t b;
    b.u = 0u;
    if (t->w != NULL) {
        b.f = *v;
    }
    x_word(t, &b.u, 4u);
    *v = b.f;
}

static void x_f32s(transfer_t *t, float *v, uint16_t n)
{
    uint16_t i;
    for (i = 0u; i < n; ++i) {
        x_f32(t, &v[i]);
    }
}

static void x_pose(transfer_t *t, nsnt_pose_t *q)
{
    x_f32(t, &q->theta_rad);
    x_f32(t, &q->x_m);
    x_f32(t, &q->y_m);
}

static void x_twist(transfer_t *t, nsnt_twist_t *u)
{
    x_f32(t, &u->omega_radps);
    x_f32(t, &u->v_mps);
}

/* A trailer count; read as 0 (and the reader marked short) when it is not in 1..max. */
static void x_trailers(transfer_t *t, uint16_t *n, uint32_t max_trailers)
{
    x_u16(t, n);
    if (t->r != NULL && (*n < 1u || (uint32_t)*n > max_trailers || (uint32_t)*n > (uint32_t)NSNT_MAX_TRAILERS)) {
        t->r->short_read = 1;
        *n = 0u;
    }
}

/* The enumerations of a configuration, as the integers on the wire. */
typedef struct {
    int32_t core, law, kind, direction;
} config_enums_t;

static void x_config(transfer_t *t, nsnt_controller_cfg_t *c, config_enums_t *e, uint32_t max_trailers)
{
    x_i32(t, &e->core);
    x_trailers(t, &c->model.n_trailers, max_trailers);
    x_f32s(t, c->model.L_m, c->model.n_trailers);
    x_f32s(t, c->model.Lh_m, c->model.n_trailers);
    x_f32(t, &c->tractor.wheel_radius_m);
    x_f32(t, &c->tractor.track_width_m);
    x_f32(t, &c->tractor.max_wheel_speed_radps);
    x_i32(t, &e->law);
    x_f32(t, &c->outer.samson.k0_pm2);
    x_f32(t, &c->outer.samson.xi);
    x_f32(t, &c->outer.kanayama.kx_ps);
    x_f32(t, &c->outer.kanayama.ky_pm2);
    x_f32(t, &c->outer.kanayama.ktheta_pm);
    x_i32(t, &e->kind);
    x_i32(t, &e->direction);
    x_f32(t, &c->reference.lissajous.ax_m);
    x_f32(t, &c->reference.lissajous.ay_m);
    x_f32(t, &c->reference.lissajous.wx_radps);
    x_f32(t, &c->reference.lissajous.wy_radps);
    x_f32(t, &c->reference.lissajous.px_rad);
    x_f32(t, &c->reference.lissajous.py_rad);
    x_f32(t, &c->reference.lissajous.cx_m);
    x_f32(t, &c->reference.lissajous.cy_m);
    x_f32(t, &c->reference.line.x0_m);
    x_f32(t, &c->reference.line.y0_m);
    x_f32(t, &c->reference.line.heading_rad);
    x_f32(t, &c->reference.line.speed_mps);
    x_f32(t, &c->rate_hz);
    x_f32s(t, c->joint_limit_rad, c->model.n_trailers);
}

/* READY's stage and status, as the integers on the wire. */
static void x_ready(transfer_t *t, pil_ready_t *ready, int32_t *stage, int32_t *status)
{
    x_i32(t, stage);
    x_i32(t, status);
    x_u16(t, &ready->check.trailer_index);
    x_u16(t, &ready->check.warnings);
    x_u32(t, &ready->max_trailers);
    x_u32(t, &ready->begin_marker);
}

static void x_inputs(transfer_t *t, pil_inputs_t *in, uint32_t max_trailers)
{
    x_u32(t, &in->time_us);
    x_u16(t, &in->valid);
    x_trailers(t, &in->n_beta, max_trailers);
    x_f32s(t, in->beta_rad, in->n_beta);
    x_pose(t, &in->q_N);
    x_f32(t, &in->wheel_right_radps);
    x_f32(t, &in->wheel_left_radps);
}

/* The two statuses of OUTPUTS (the step's and the telemetry's), as the integers on the wire. */
static void x_outputs(transfer_t *t, pil_outputs_t *out, int32_t *status, int32_t *tm_status, uint32_t max_trailers)
{
    nsnt_telemetry_t *tm = &out->telemetry;
    x_i32(t, status);
    x_f32(t, &out->command_right_radps);
    x_f32(t, &out->command_left_radps);
    x_u32(t, &tm->step);
    x_f32(t, &tm->t_s);
    x_pose(t, &tm->ref.pose);
    x_twist(t, &tm->ref.u);
    x_pose(t, &tm->q_N);
    x_trailers(t, &tm->n_trailers, max_trailers);
    x_f32s(t, tm->beta_rad, tm->n_trailers);
    x_f32(t, &tm->e_N.theta_rad);
    x_f32(t, &tm->e_N.x_m);
    x_f32(t, &tm->e_N.y_m);
    x_twist(t, &tm->phi);
    x_twist(t, &tm->u0_raw);
    x_twist(t, &tm->u0_cmd);
    x_f32(t, &tm->scale);
    x_f32(t, &tm->wheel_right_radps);
    x_f32(t, &tm->wheel_left_radps);
    x_u16(t, &tm->jackknife_joints);
    x_u16(t, &tm->faults);
    x_i16(t, &tm->estimated);
    x_u16(t, &tm->camera_fused);
    x_u32(t, &tm->camera_accepted);
    x_u32(t, &tm->camera_rejected);
    x_f32(t, &tm->stop_factor);
    x_i32(t, tm_status);
}

static transfer_t writing(pil_writer_t *w)
{
    transfer_t t;
    t.w = w;
    t.r = NULL;
    return t;
}

static transfer_t reading(pil_reader_t *r)
{
    transfer_t t;
    t.w = NULL;
    t.r = r;
    return t;
}

/* 1 when r was read to its end exactly. */
static int16_t read_whole(const pil_reader_t *r)
{
    return (int16_t)(!r->short_read && r->position == r->length);
}

void pil_encode_config(pil_writer_t *w, const pil_config_t *config)
{
    pil_config_t copy = *config;
    config_enums_t e;
    transfer_t t = writing(w);
    e.core = (int32_t)copy.core;
    e.law = (int32_t)copy.controller.outer.law;
    e.kind = (int32_t)copy.controller.reference.kind;
    e.direction = (int32_t)copy.controller.reference.direction;
    x_config(&t, &copy.controller, &e, PIL_WIRE_MAX_TRAILERS);
}

uint16_t pil_config_trailers(const pil_reader_t *r)
{
    pil_reader_t peek = *r;
    int32_t core = 0;
    uint16_t n = 0u;
    transfer_t t = reading(&peek);
    x_i32(&t, &core);
    x_u16(&t, &n);
    return peek.short_read ? 0u : n;
}

int16_t pil_decode_config(pil_reader_t *r, pil_config_t *config, uint32_t max_trailers)
{
    nsnt_controller_cfg_t *c = &config->controller;
    config_enums_t e;
    transfer_t t = reading(r);
    x_config(&t, c, &e, max_trailers);
    if (e.core < (int32_t)NSNT_CORE_FLOAT || e.core > (int32_t)NSNT_CORE_FIXED || e.law < 0 ||
        e.law >= (int32_t)NSNT_LAW_COUNT ||
        (e.kind != (int32_t)NSNT_REF_LISSAJOUS && e.kind != (int32_t)NSNT_REF_LINE) ||
        (e.direction != (int32_t)NSNT_DIR_FORWARD && e.direction != (int32_t)NSNT_DIR_BACKWARD)) {
        return 0;
    }
    config->core = e.core == (int32_t)NSNT_CORE_FLOAT ? NSNT_CORE_FLOAT : NSNT_CORE_FIXED;
    c->outer.law = e.law == (int32_t)NSNT_LAW_SAMSON ? NSNT_LAW_SAMSON : NSNT_LAW_KANAYAMA;
    c->reference.kind = e.kind == (int32_t)NSNT_REF_LISSAJOUS ? NSNT_REF_LISSAJOUS : NSNT_REF_LINE;
    c->reference.direction = e.direction == (int32_t)NSNT_DIR_FORWARD ? NSNT_DIR_FORWARD : NSNT_DIR_BACKWARD;
    return read_whole(r);
}

void pil_encode_ready(pil_writer_t *w, const pil_ready_t *ready)
{
    pil_ready_t copy = *ready;
    int32_t stage = (int32_t)copy.stage, status = (int32_t)copy.check.status;
    transfer_t t = writing(w);
    x_ready(&t, &copy, &stage, &status);
}

int16_t pil_decode_ready(pil_reader_t *r, pil_ready_t *ready)
{
    int32_t stage = 0, status = 0;
    transfer_t t = reading(r);
    x_ready(&t, ready, &stage, &status);
    if (stage < (int32_t)PIL_STAGE_DONE || stage > (int32_t)PIL_STAGE_CORE) {
        return 0;
    }
    ready->stage = (pil_stage_t)stage;
    ready->check.status = (nsnt_status_t)status;
    return read_whole(r);
}

void pil_encode_inputs(pil_writer_t *w, const pil_inputs_t *inputs)
{
    pil_inputs_t copy = *inputs;
    transfer_t t = writing(w);
    x_inputs(&t, &copy, PIL_WIRE_MAX_TRAILERS);
}

int16_t pil_decode_inputs(pil_reader_t *r, pil_inputs_t *inputs, uint32_t max_trailers)
{
    transfer_t t = reading(r);
    x_inputs(&t, inputs, max_trailers);
    return read_whole(r);
}

void pil_encode_outputs(pil_writer_t *w, const pil_outputs_t *outputs)
{
    pil_outputs_t copy = *outputs;
    int32_t status = (int32_t)copy.status, tm_status = (int32_t)copy.telemetry.status;
    transfer_t t = writing(w);
    x_outputs(&t, &copy, &status, &tm_status, PIL_WIRE_MAX_TRAILERS);
}

int16_t pil_decode_outputs(pil_reader_t *r, pil_outputs_t *outputs, uint32_t max_trailers)
{
    int32_t status = 0, tm_status = 0;
    transfer_t t = reading(r);
    x_outputs(&t, outputs, &status, &tm_status, max_trailers);
    outputs->status = (nsnt_status_t)status;
    outputs->telemetry.status = (nsnt_status_t)tm_status;
    return read_whole(r);
}

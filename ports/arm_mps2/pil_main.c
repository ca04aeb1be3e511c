/* pil_main.c - the 100 Hz control task on the emulated MCU, in the loop with
 * the host's plant (nsnt-sim --pil m4f, docs/pil.md). The frames of
 * pil_wire.h travel over the semihosting file ":tt", which QEMU
 * (target=native) connects to its own standard input and output.
 *
 * CONFIG sets the task up (init, then the numeric core) and is answered by
 * READY; each INPUTS becomes the HAL's readings, the step runs between the
 * period markers (bench_markers.h, the instruction-count plugin's bounds),
 * and OUTPUTS goes back with the same sequence number. END exits 0. A bad
 * frame is answered by ERROR naming what was wrong, and the image exits
 * with status 4; a period before a successful CONFIG likewise. */
#include <stdint.h>

#include "bench_markers.h"
#include "hal_pil.h"
#include "nsnt/control_task.h"
#include "pil_wire.h"
#include "semihost.h"

#define PIL_EXIT_BAD_FRAME 4

static nsnt_control_task_t g_task; /* static storage, as on the robot */
static unsigned char g_rx[PIL_WIRE_MAX_FRAME];
static unsigned char g_tx[PIL_WIRE_MAX_FRAME];
static int32_t g_in = -1;
static int32_t g_out = -1;

/* Sends the frame w holds; exits when the console takes less than all of it. */
static void send(pil_writer_t *w, pil_frame_type_t type, uint32_t sequence)
{
    const uint32_t n = pil_frame_seal(w, type, sequence);
    if (n == 0u || semihost_write(g_out, g_tx, n) != 0u) {
        semihost_write0("nsnt pil: cannot send a frame\n");
        semihost_exit(PIL_EXIT_BAD_FRAME);
    }
}

/* Answers with ERROR (text) and exits with PIL_EXIT_BAD_FRAME. */
static void refuse(const char *text, uint32_t sequence)
{
    pil_writer_t w = pil_payload_writer(g_tx, (uint32_t)sizeof g_tx);
    uint32_t i;
    for (i = 0u; text[i] != '\0' && w.length < w.capacity; ++i) {
        w.bytes[i] = (unsigned char)text[i];
        ++w.length;
    }
    send(&w, PIL_FRAME_ERROR, sequence);
    semihost_exit(PIL_EXIT_BAD_FRAME);
}

/* Reads one frame into g_rx; returns its payload length (type and sequence
 * through the pointers). Refuses a frame cut short, a bad header or a bad
 * checksum. */
static uint32_t receive(uint16_t *type, uint32_t *sequence)
{
    uint32_t length;
    if (semihost_read(g_in, g_rx, PIL_WIRE_HEADER_BYTES) != 0u) {
        refuse("input ended inside a frame header", 0u);
    }
    if (!pil_frame_header(g_rx, type, sequence, &length)) {
        refuse("bad frame header (magic or payload length)", *sequence);
    }
    if (semihost_read(g_in, &g_rx[PIL_WIRE_HEADER_BYTES], length + PIL_WIRE_CHECK_BYTES) != 0u) {
        refuse("input ended inside a frame", *sequence);
    }
    if (!pil_frame_check(g_rx, length)) {
        refuse("checksum mismatch", *sequence);
    }
    return length;
}

/* Sets the task up from a CONFIG payload and answers READY; returns 1 when
 * periods may follow. */
static int16_t configure(uint32_t length, uint32_t sequence)
{
    static pil_config_t config;
    pil_reader_t r = pil_payload_reader(g_rx, length);
    pil_writer_t w = pil_payload_writer(g_tx, (uint32_t)sizeof g_tx);
    pil_ready_t ready;
    ready.stage = PIL_STAGE_DONE;
    ready.check.status = NSNT_OK;
    ready.check.trailer_index = 0u;
    ready.check.warnings = 0u;
    ready.max_trailers = (uint32_t)NSNT_MAX_TRAILERS;
    ready.begin_marker = (uint32_t)(uintptr_t)&nsnt_bench_period_begin & ~1u; /* without the Thumb bit */
    if ((uint32_t)pil_config_trailers(&r) > (uint32_t)NSNT_MAX_TRAILERS) {
        ready.stage = PIL_STAGE_TRAILERS;
    } else if (!pil_decode_config(&r, &config, (uint32_t)NSNT_MAX_TRAILERS)) {
        refuse("bad CONFIG record", sequence);
    } else {
        ready.check = nsnt_control_task_init(&g_task, &config.controller);
        if (ready.check.status != NSNT_OK) {
            ready.stage = PIL_STAGE_INIT;
        } else {
            ready.check = nsnt_control_task_use_core(&g_task, config.core);
            if (ready.check.status != NSNT_OK) {
                ready.stage = PIL_STAGE_CORE;
            }
        }
    }
    pil_encode_ready(&w, &ready);
    send(&w, PIL_FRAME_READY, sequence);
    return (int16_t)(ready.stage == PIL_STAGE_DONE);
}

/* Runs one period from an INPUTS payload and answers OUTPUTS. */
static void period(uint32_t length, uint32_t sequence)
{
    static pil_inputs_t inputs;
    static pil_outputs_t outputs;
    pil_reader_t r = pil_payload_reader(g_rx, length);
    pil_writer_t w = pil_payload_writer(g_tx, (uint32_t)sizeof g_tx);
    if (!pil_decode_inputs(&r, &inputs, (uint32_t)NSNT_MAX_TRAILERS)) {
        refuse("bad INPUTS record", sequence);
    }
    hal_pil_set_inputs(&inputs);
    nsnt_bench_period_begin();
    outputs.status = nsnt_control_task_step(&g_task);
    nsnt_bench_period_end();
    hal_pil_wheel_command(&outputs.command_right_radps, &outputs.command_left_radps);
    outputs.telemetry = g_task.telemetry;
    pil_encode_outputs(&w, &outputs);
    send(&w, PIL_FRAME_OUTPUTS, sequence);
}

int main(void)
{
    int16_t ready = 0;
    g_in = semihost_open_console(0);
    g_out = semihost_open_console(1);
    if (g_in < 0 || g_out < 0) {
        semihost_write0("nsnt pil: the semihosting file :tt cannot be opened\n");
        return PIL_EXIT_BAD_FRAME;
    }
    for (;;) {
        uint16_t type;
        uint32_t sequence = 0u;
        const uint32_t length = receive(&type, &sequence);
        if (type == (uint16_t)PIL_FRAME_CONFIG) {
            ready = configure(length, sequence);
        } else if (type == (uint16_t)PIL_FRAME_INPUTS) {
            if (!ready) {
                refuse("INPUTS before a configuration the task accepted", sequence);
            }
            period(length, sequence);
        } else if (type == (uint16_t)PIL_FRAME_END) {
            return 0;
        } else {
            refuse("unknown frame type", sequence);
        }
    }
}

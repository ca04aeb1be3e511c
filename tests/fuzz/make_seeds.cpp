// make_seeds.cpp - writes the binary seed corpora of the fuzz targets
// (tests/fuzz/corpus/<target>/) from the codec itself, so that every seed
// frame is a valid encoding of its message:
//
//   nsnt-fuzz-seeds tests/fuzz/corpus
//
//   can_decode/<message>   three frames of the message: every signal at its
//                          minimum, at the value nearest zero, at its maximum
//                          (counters 1, 2, 3)
//   can_link/<message>     the same frames received one period apart, then a pop
//   can_link/camera_pair   a camera_pose and its camera_pose_time, then a pop
//   control_task/*         sensor records: HAL pose, estimator with camera,
//                          NaN joint angles (the format of control_task_fuzz.cpp)
//   pil_wire/*             a CONFIG, READY, INPUTS and OUTPUTS payload of three
//                          trailers behind the selector byte of pil_wire_fuzz.cpp,
//                          and a whole CONFIG frame
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "fuzz_frames.hpp"
#include "fuzz_records.hpp"
#include "pil_wire.h"

namespace {

using Bytes = std::vector<uint8_t>;

// Where each signal of a seed frame sits in its range.
enum class Fill {
    kMin,
    kNearZero,
    kMax
};

// Returns the raw value of s for fill.
int64_t fill_raw(const nsnt_can_signal_t &s, Fill fill)
{
    switch (fill) {
    case Fill::kMin:
        return s.raw_min;
    case Fill::kMax:
        return s.raw_max;
    case Fill::kNearZero:
        break;
    }
    return s.raw_min > 0 ? s.raw_min : (s.raw_max < 0 ? s.raw_max : 0);
}

// Encodes message index m with every signal at fill and the given counter;
// returns false when the codec refuses those values (a multiplexer outside
// its groups, say).
bool encode(uint16_t m, Fill fill, int64_t counter, nsnt_can_frame_t *out)
{
    nsnt_can_values_t v{};
    v.message = m;
    const nsnt_can_message_t &msg = nsnt_can_messages[m];
    for (uint16_t i = 0; i < msg.n_signals; ++i) {
        v.raw[i] = fill_raw(msg.signals[i], fill);
    }
    v.raw[NSNT_CAN_SIG_COUNTER] = counter;
    if (msg.mux_signal >= 0) {
        v.raw[msg.mux_signal] = 0; // the first group
    }
    return nsnt_can_encode(&v, out).error == NSNT_CAN_OK;
}

// Returns the frames of message m at its three fills (those the codec takes).
std::vector<nsnt_can_frame_t> frames_of(uint16_t m)
{
    std::vector<nsnt_can_frame_t> frames;
    int64_t counter = 1;
    for (Fill fill : {Fill::kMin, Fill::kNearZero, Fill::kMax}) {
        nsnt_can_frame_t f{};
        if (encode(m, fill, counter, &f)) {
            frames.push_back(f);
            ++counter;
        }
    }
    return frames;
}

void put_u16(Bytes &b, uint32_t v)
{
    b.push_back(static_cast<uint8_t>(v & 0xFFu));
    b.push_back(static_cast<uint8_t>((v >> 8) & 0xFFu));
}

void put_u32(Bytes &b, uint32_t v)
{
    put_u16(b, v & 0xFFFFu);
    put_u16(b, v >> 16);
}

// Writes bytes to dir/name; returns false (and says so) on failure.
bool write(const std::string &dir, const std::string &name, const Bytes &bytes)
{
    const std::string path = dir + "/" + name;
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
        std::fprintf(stderr, "nsnt-fuzz-seeds: cannot write %s\n", path.c_str());
        return false;
    }
    return true;
}

// The link's input header: default heartbeat timeout, clock 0, up to 255 records.
Bytes link_header()
{
    Bytes b;
    put_u32(b, 0u);
    put_u32(b, 0u);
    b.push_back(255u);
    return b;
}

// Appends a link record receiving f at standstill 10 ms after the previous one.
void link_receive(Bytes &b, const nsnt_can_frame_t &f)
{
    b.push_back(nsnt::fuzz::kLinkReceive);
    put_u16(b, 10000u);
    nsnt::fuzz::write_frame(f, b);
}

// Appends a link record that pops the queues.
void link_pop(Bytes &b)
{
    b.push_back(nsnt::fuzz::kLinkPop);
    put_u16(b, 1000u);
}

// Returns a control-task input: pose source, then periods of zero readings
// (zero bytes are readings at the reference's start) with these flags.
// (EA: 3 trailers).
Bytes task_input(bool estimator, uint32_t flags, int periods, uint8_t reading_byte)
{
    using namespace nsnt::fuzz;
    Bytes b;
    b.push_back(estimator ? 1u : 0u);
    const int reading_bytes = (flags & kTaskAnyFloat) != 0u ? 4 : 2;
    for (int k = 0; k < periods; ++k) {
        b.push_back(static_cast<uint8_t>(flags));
        const int readings = 3 + 2 + 3 + ((flags & kTaskCamera) != 0u ? 3 : 0);
        for (int i = 0; i < readings * reading_bytes; ++i) {
            b.push_back(reading_byte);
        }
        if ((flags & kTaskCamera) != 0u) {
            put_u16(b, 0u); // camera age
        }
    }
    return b;
}

} // namespace

// Returns the selector byte of pil_wire_fuzz.cpp (record: 1 CONFIG, 2 READY,
// 3 INPUTS, 4 OUTPUTS; 0 a whole frame) then what encode writes: the payload,
// or with whole the sealed frame of type.
template <typename Encode>
Bytes pil_seed(uint32_t selector, Encode encode, bool whole, pil_frame_type_t type)
{
    Bytes frame(PIL_WIRE_MAX_FRAME);
    pil_writer_t w = pil_payload_writer(frame.data(), static_cast<uint32_t>(frame.size()));
    encode(&w);
    Bytes seed{static_cast<uint8_t>(selector)};
    if (whole) {
        const uint32_t n = pil_frame_seal(&w, type, 1u);
        seed.insert(seed.end(), frame.begin(), frame.begin() + n);
    } else {
        seed.insert(seed.end(), w.bytes, w.bytes + w.length);
    }
    return seed;
}

// Writes the pil_wire seeds into dir; returns false on a failed write.
bool write_pil_seeds(const std::string &dir)
{
    // Selectors whose trailer limit (1 + (selector >> 3) % NSNT_MAX_TRAILERS) admits three.
    constexpr uint32_t kConfig = 1u + 5u * 4u, kInputs = 3u + 5u * 8u, kOutputs = 4u + 5u * 8u;
    pil_config_t config{};
    config.controller.model.n_trailers = 3u;
    config.controller.reference.kind = NSNT_REF_LISSAJOUS;
    config.core = NSNT_CORE_FLOAT;
    pil_ready_t ready{};
    ready.max_trailers = NSNT_MAX_TRAILERS;
    pil_inputs_t inputs{};
    inputs.n_beta = 3u;
    inputs.valid = PIL_VALID_JOINTS | PIL_VALID_POSE | PIL_VALID_WHEELS;
    pil_outputs_t outputs{};
    outputs.telemetry.n_trailers = 3u;
    const auto config_of = [&config](pil_writer_t *w) {
        pil_encode_config(w, &config);
    };
    bool ok = write(dir, "config_n3", pil_seed(kConfig, config_of, false, PIL_FRAME_CONFIG));
    ok = write(dir, "config_n3_frame", pil_seed(0u, config_of, true, PIL_FRAME_CONFIG)) && ok;
    ok = write(dir, "ready",
               pil_seed(
                   2u, [&ready](pil_writer_t *w) { pil_encode_ready(w, &ready); }, false, PIL_FRAME_READY)) &&
         ok;
    ok = write(dir, "inputs_n3",
               pil_seed(
                   kInputs, [&inputs](pil_writer_t *w) { pil_encode_inputs(w, &inputs); }, false, PIL_FRAME_INPUTS)) &&
         ok;
    ok = write(dir, "outputs_n3",
               pil_seed(
                   kOutputs, [&outputs](pil_writer_t *w) { pil_encode_outputs(w, &outputs); }, false,
                   PIL_FRAME_OUTPUTS)) &&
         ok;
    return ok;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(
            stderr, "usage: nsnt-fuzz-seeds CORPUS_DIR (its can_decode/, can_link/, control_task/, pil_wire/ exist)\n");
        return 2;
    }
    const std::string root = argv[1];
    bool ok = true;
    for (uint16_t m = 0; m < NSNT_CAN_MESSAGE_COUNT; ++m) {
        const std::vector<nsnt_can_frame_t> frames = frames_of(m);
        if (frames.empty()) {
            std::fprintf(stderr, "nsnt-fuzz-seeds: no seed frame of %s\n", nsnt_can_messages[m].name);
            ok = false;
            continue;
        }
        Bytes decode;
        Bytes link = link_header();
        for (const nsnt_can_frame_t &f : frames) {
            nsnt::fuzz::write_frame(f, decode);
            link_receive(link, f);
        }
        link_pop(link);
        ok = write(root + "/can_decode", nsnt_can_messages[m].name, decode) && ok;
        ok = write(root + "/can_link", nsnt_can_messages[m].name, link) && ok;
    }
    nsnt_can_frame_t pose{};
    nsnt_can_frame_t time{};
    if (encode(NSNT_CAN_MSG_CAMERA_POSE, Fill::kNearZero, 1, &pose) &&
        encode(NSNT_CAN_MSG_CAMERA_POSE_TIME, Fill::kNearZero, 1, &time)) {
        Bytes pair = link_header();
        link_receive(pair, pose);
        link_receive(pair, time);
        link_pop(pair);
        ok = write(root + "/can_link", "camera_pair", pair) && ok;
    } else {
        std::fprintf(stderr, "nsnt-fuzz-seeds: the camera pair does not encode\n");
        ok = false;
    }
    using namespace nsnt::fuzz;
    const uint32_t valid = kTaskJointsValid | kTaskWheelsValid | kTaskPoseValid;
    ok = write(root + "/control_task", "hal_pose", task_input(false, valid, 50, 0u)) && ok;
    ok = write(root + "/control_task", "estimator_camera", task_input(true, valid | kTaskCamera, 50, 0u)) && ok;
    ok =
        write(root + "/control_task", "nan_joints", task_input(true, valid | kTaskCamera | kTaskAnyFloat, 20, 0xFFu)) &&
        ok;
    ok = write_pil_seeds(root + "/pil_wire") && ok;
    return ok ? 0 : 1;
}

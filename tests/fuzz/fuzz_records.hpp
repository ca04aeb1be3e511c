// fuzz_records.hpp - the input formats of the link and control-task targets,
// shared with the seed generator (make_seeds.cpp) that writes their corpora.
#ifndef NSNT_FUZZ_RECORDS_HPP
#define NSNT_FUZZ_RECORDS_HPP

#include <cstdint>

namespace nsnt::fuzz {

// can_link_fuzz: u32 heartbeat timeout, u32 clock, u8 record count, then
// records of u8 operation (mod kLinkOpCount), u16 clock step [us] and, for a
// receive, a frame record (fuzz_frames.hpp); then the telemetry values.
enum LinkOp : uint32_t {
    kLinkReceive = 0,       // a frame at standstill
    kLinkReceiveMoving = 1, // a frame while the vehicle moves
    kLinkTick = 2,          // nsnt_can_link_tick
    kLinkPop = 3,           // take every camera pose and command waiting
    kLinkOpCount = 4
};

// control_task_fuzz: u8 pose source (bit 0: the estimator), then period
// records: u8 flags, [u32 clock step if kTaskClockJump], N joint angles, 2
// wheel speeds, 3 pose values, [3 camera values, u16 age / 4 us if
// kTaskCamera], [u32 start offset if kTaskStart]. A reading is a u32 float
// bit pattern with kTaskAnyFloat, else an i16 around the reference's start.
inline constexpr uint32_t kTaskJointsValid = 0x01u;
inline constexpr uint32_t kTaskWheelsValid = 0x02u;
inline constexpr uint32_t kTaskPoseValid = 0x04u;
inline constexpr uint32_t kTaskCamera = 0x08u;    // queue one camera pose
inline constexpr uint32_t kTaskRearm = 0x10u;     // the operator's re-arm before the step
inline constexpr uint32_t kTaskStart = 0x20u;     // the operator's start before the step
inline constexpr uint32_t kTaskAnyFloat = 0x40u;  // readings as raw float bits (NaN, inf, huge)
inline constexpr uint32_t kTaskClockJump = 0x80u; // the clock moves by an arbitrary 32-bit step, else one period

} // namespace nsnt::fuzz

#endif // NSNT_FUZZ_RECORDS_HPP

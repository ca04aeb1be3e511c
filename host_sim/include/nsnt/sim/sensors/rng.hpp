// nsnt/sim/sensors/rng.hpp - the simulator's random numbers: one std::mt19937_64
// stream per noise source, seeded by a fixed derivation from the run's seed,
// and distributions written here (not std::normal_distribution, whose output
// differs between standard libraries), so that a seed gives the same bytes on
// any platform with the same libm. Never std::random_device.
#pragma once

#include <cstdint>
#include <random>

namespace nsnt::sim {

// Stream identifiers: changing one source's use of its stream leaves the others unchanged.
enum class RandomStream : std::uint64_t {
    camera_noise = 1,
    camera_latency = 2,
    camera_dropout = 3,
    camera_outlier = 4,
    can_loss = 5,
    can_corruption = 6,
    can_replay = 7,
    encoder_garble = 8,
};

// Returns the seed of stream for a run seeded with seed (SplitMix64 of both).
std::uint64_t derive_seed(std::uint64_t seed, RandomStream stream);

class Rng {
public:
    // Returns the generator of stream for a run's seed.
    Rng(std::uint64_t seed, RandomStream stream) : engine_(derive_seed(seed, stream)) {}

    // Returns a uniform number in [0, 1) with 53 random bits.
    double uniform01();

    // Returns a uniform number in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

    // Returns a standard normal number (Box-Muller, both halves used).
    double normal();

    // Returns true with probability p.
    bool bernoulli(double p) { return uniform01() < p; }

private:
    std::mt19937_64 engine_;
    bool has_spare_ = false;
    double spare_ = 0.0;
};

} // namespace nsnt::sim

// Deterministic random numbers for the simulator. std:: distributions are
// not specified bit-for-bit across standard libraries, so the simulator
// draws from its own generator and transforms, making a run a pure function
// of its seed on every platform (DESIGN.md invariant 4).
#pragma once

#include <cmath>
#include <cstdint>

namespace swarmhh::sim {

// SplitMix64 (Steele, Lea, Flood 2014): used to derive independent stream
// seeds from (run seed, stream id).
inline uint64_t splitmix64(uint64_t &state)
{
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// xoshiro256** (Blackman, Vigna 2018).
class Rng {
public:
    Rng() : Rng(0, 0) {}
    // A stream for `stream` (a component tag, robot id, ...) under `seed`.
    Rng(uint64_t seed, uint64_t stream)
    {
        uint64_t sm = seed ^ (stream * 0xD1B54A32D192ED03ull);
        for (auto &w : s_) w = splitmix64(sm);
    }

    uint64_t next_u64()
    {
        const uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    uint32_t next_u32() { return static_cast<uint32_t>(next_u64() >> 32); }
    // Uniform in [0, 1) with 53 random bits.
    double unit() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
    bool bernoulli(double p) { return unit() < p; }
    // Standard normal by Box–Muller, both values of each pair used in turn
    // (the stream position still depends only on the number of calls).
    double normal()
    {
        if (has_spare_) {
            has_spare_ = false;
            return spare_;
        }
        const double u1 = 1.0 - unit();  // (0, 1]
        const double u2 = unit();
        const double r = std::sqrt(-2.0 * std::log(u1));
        const double a = 6.283185307179586 * u2;
        spare_ = r * std::sin(a);
        has_spare_ = true;
        return r * std::cos(a);
    }

private:
    static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    uint64_t s_[4];
    double spare_ = 0.0;
    bool has_spare_ = false;
};

// Stream tags: one per consumer of randomness.
enum class RngStream : uint64_t {
    kLayout = 1,
    kDynamicObstacles = 2,
    kRadio = 3,
    kSensorBase = 1000,    // + robot index
    kFirmwareBase = 5000,  // + robot index: the robot's HAL random source
    kDqnTrainerBase = 9000,  // + robot index: the in-process DQN trainer's seed (sim/dqn_host.hpp)
};

inline Rng make_rng(uint64_t seed, RngStream s, uint64_t offset = 0)
{
    return Rng(seed, static_cast<uint64_t>(s) + offset);
}

}  // namespace swarmhh::sim

// The trainer's own random numbers: SplitMix64 (Steele, Lea, Flood 2014),
// with its own uniform transforms, so that training is a pure function of
// its seed on every standard library (std:: distributions are not
// specified bit for bit). No wall clock anywhere in the trainer.
#pragma once

#include <cstdint>

namespace swarmhh::train {

class Rng {
public:
    explicit Rng(uint64_t seed) : state_(seed ^ 0x6A09E667F3BCC909ull) {}

    uint64_t next_u64()
    {
        uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    // Uniform in [0, 1): the top 53 bits as a double.
    double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

    // Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    // Uniform integer in [0, n), n > 0, without modulo bias (Lemire's
    // multiply-shift with rejection).
    uint64_t below(uint64_t n)
    {
        for (;;) {
            const unsigned __int128 m = static_cast<unsigned __int128>(next_u64()) * n;
            const uint64_t low = static_cast<uint64_t>(m);
            if (low >= n || low >= (0 - n) % n) {
                return static_cast<uint64_t>(m >> 64);
            }
        }
    }

private:
    uint64_t state_;
};

} // namespace swarmhh::train

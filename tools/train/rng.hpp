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

    // Uniform integer in [0, n), n > 0, without modulo bias: draws below
    // 2^64 mod n are rejected, so the accepted range is a multiple of n
    // (OpenBSD's arc4random_uniform).
    uint64_t below(uint64_t n)
    {
        const uint64_t threshold = (0 - n) % n; // 2^64 mod n
        for (;;) {
            const uint64_t x = next_u64();
            if (x >= threshold) {
                return x % n;
            }
        }
    }

private:
    uint64_t state_;
};

} // namespace swarmhh::train

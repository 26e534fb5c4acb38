// The experience replay memory E of Alg. 13 and 14 (line 2: "initialise
// replay memory E to capacity N"; Table 6.1: N = 15,000): a ring of the
// last N transitions (s, h or a, r, s'), the oldest replaced when full
// (counted), and mini-batches drawn uniformly without replacement from
// the trainer's own generator.
#pragma once

#include <Eigen/Dense>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "rng.hpp"

namespace swarmhh::train {

class Replay {
public:
    using Matrix = Eigen::MatrixXf;
    using Vector = Eigen::VectorXf;

    Replay(int state_size, std::size_t capacity)
        : s_(state_size, static_cast<Eigen::Index>(capacity)),
          s2_(state_size, static_cast<Eigen::Index>(capacity)),
          a_(capacity), r_(capacity), capacity_(capacity)
    {
        if (capacity == 0 || state_size <= 0) {
            throw std::invalid_argument("a replay memory needs a capacity and a state size");
        }
    }

    // Store one transition; when full, it replaces the oldest.
    void push(const Vector &s, int action, float reward, const Vector &s_next)
    {
        if (s.size() != s_.rows() || s_next.size() != s_.rows()) {
            throw std::invalid_argument("transition state size differs from the memory's");
        }
        const auto at = static_cast<Eigen::Index>(next_);
        s_.col(at) = s;
        s2_.col(at) = s_next;
        a_[next_] = action;
        r_[next_] = reward;
        next_ = (next_ + 1) % capacity_;
        if (size_ < capacity_) {
            ++size_;
        } else {
            ++replaced_;
        }
        ++pushed_;
    }

    std::size_t size() const { return size_; }
    std::size_t capacity() const { return capacity_; }
    uint64_t pushed() const { return pushed_; }
    uint64_t replaced() const { return replaced_; }

    // Indices of `batch` distinct stored transitions (batch ≤ size()).
    std::vector<std::size_t> sample_indices(std::size_t batch, Rng &rng) const
    {
        if (batch > size_) {
            throw std::invalid_argument("batch larger than the stored transitions");
        }
        std::vector<std::size_t> idx;
        idx.reserve(batch);
        while (idx.size() < batch) { // batch ≪ size: rejection of repeats is cheap
            const std::size_t i = static_cast<std::size_t>(rng.below(size_));
            bool seen = false;
            for (std::size_t j : idx) {
                seen = seen || j == i;
            }
            if (!seen) {
                idx.push_back(i);
            }
        }
        return idx;
    }

    // Transition i of the storage (0 .. size()−1; not in age order).
    auto state(std::size_t i) const { return s_.col(static_cast<Eigen::Index>(i)); }
    auto next_state(std::size_t i) const { return s2_.col(static_cast<Eigen::Index>(i)); }
    int action(std::size_t i) const { return a_[i]; }
    float reward(std::size_t i) const { return r_[i]; }

private:
    Matrix s_, s2_;
    std::vector<int> a_;
    std::vector<float> r_;
    std::size_t capacity_;
    std::size_t next_ = 0;
    std::size_t size_ = 0;
    uint64_t pushed_ = 0;
    uint64_t replaced_ = 0;
};

} // namespace swarmhh::train

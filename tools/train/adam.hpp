// Adam (Kingma & Ba 2015) over an Mlp's parameters, with Table 6.1's
// α = 0.001, β₁ = 0.9, β₂ = 0.999 (the thesis names Adam as "[55]").
// ε̂ = 1e−8, the paper's default, is not in the thesis. Per parameter θ
// with gradient g at step t = 1, 2, ...:
//   m ← β₁ m + (1 − β₁) g,  v ← β₂ v + (1 − β₂) g²,
//   θ ← θ − α (m / (1 − β₁ᵗ)) / (√(v / (1 − β₂ᵗ)) + ε̂)
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "mlp.hpp"

namespace swarmhh::train {

struct AdamConfig {
    double alpha = 0.001;  // Table 6.1: learning rate
    double beta1 = 0.9;    // Table 6.1
    double beta2 = 0.999;  // Table 6.1
    double epsilon = 1e-8; // not in the thesis: Kingma & Ba's default
};

template <typename T>
class Adam {
public:
    using Net = Mlp<T>;

    Adam() = default;
    Adam(const Net &net, const AdamConfig &cfg) : cfg_(cfg)
    {
        for (int l = 0; l < net.layers(); ++l) {
            mw_.push_back(Net::Matrix::Zero(net.weight(l).rows(), net.weight(l).cols()));
            vw_.push_back(mw_.back());
            mb_.push_back(Net::Vector::Zero(net.bias(l).size()));
            vb_.push_back(mb_.back());
        }
    }

    // One update of every parameter of `net` from its stored gradients.
    void step(Net &net)
    {
        ++t_;
        const T c1 = static_cast<T>(1.0 - std::pow(cfg_.beta1, static_cast<double>(t_)));
        const T c2 = static_cast<T>(1.0 - std::pow(cfg_.beta2, static_cast<double>(t_)));
        for (int l = 0; l < net.layers(); ++l) {
            update(net.weight(l), net.weight_grad(l), mw_[l], vw_[l], c1, c2);
            update(net.bias(l), net.bias_grad(l), mb_[l], vb_[l], c1, c2);
        }
    }

    uint64_t steps() const { return t_; }
    const AdamConfig &config() const { return cfg_; }

    // The moments and the step count, to save and restore a run
    // (trainer_state.hpp): layer l's first and second moments of its
    // weights and biases.
    typename Net::Matrix &m_weight(int l) { return mw_[l]; }
    typename Net::Matrix &v_weight(int l) { return vw_[l]; }
    typename Net::Vector &m_bias(int l) { return mb_[l]; }
    typename Net::Vector &v_bias(int l) { return vb_[l]; }
    const typename Net::Matrix &m_weight(int l) const { return mw_[l]; }
    const typename Net::Matrix &v_weight(int l) const { return vw_[l]; }
    const typename Net::Vector &m_bias(int l) const { return mb_[l]; }
    const typename Net::Vector &v_bias(int l) const { return vb_[l]; }
    void set_steps(uint64_t t) { t_ = t; }

private:
    template <typename M>
    void update(M &theta, const M &g, M &m, M &v, T c1, T c2)
    {
        const T b1 = static_cast<T>(cfg_.beta1);
        const T b2 = static_cast<T>(cfg_.beta2);
        m = b1 * m + (T(1) - b1) * g;
        v = b2 * v + (T(1) - b2) * g.cwiseProduct(g);
        const T a = static_cast<T>(cfg_.alpha);
        const T e = static_cast<T>(cfg_.epsilon);
        theta.array() -= a * (m.array() / c1) / ((v.array() / c2).sqrt() + e);
    }

    AdamConfig cfg_;
    uint64_t t_ = 0;
    std::vector<typename Net::Matrix> mw_, vw_;
    std::vector<typename Net::Vector> mb_, vb_;
};

} // namespace swarmhh::train

// The Double DQN trainer of ddqn.hpp.
#include "ddqn.hpp"

#include <stdexcept>

namespace swarmhh::train {

DdqnConfig ddqn_default_config()
{
    return DdqnConfig{};
}

Eigen::VectorXf ddqn_targets(const Eigen::MatrixXf &q_online_next, const Eigen::MatrixXf &q_target_next,
                             const Eigen::VectorXf &r, float gamma)
{
    if (q_online_next.rows() != q_target_next.rows() || q_online_next.cols() != q_target_next.cols() ||
        r.size() != q_online_next.cols()) {
        throw std::invalid_argument("ddqn_targets: shapes differ");
    }
    Eigen::VectorXf y(r.size());
    for (Eigen::Index b = 0; b < r.size(); ++b) {
        Eigen::Index best = 0; // argmax by θ, the lowest index among equals
        for (Eigen::Index h = 1; h < q_online_next.rows(); ++h) {
            if (q_online_next(h, b) > q_online_next(best, b)) {
                best = h;
            }
        }
        y(b) = r(b) + gamma * q_target_next(best, b); // evaluated by θ'
    }
    return y;
}

DdqnTrainer::DdqnTrainer(const DdqnConfig &cfg)
    : cfg_(cfg), rng_(cfg.seed), online_(cfg.sizes, rng_), target_(online_), adam_(online_, cfg.adam),
      replay_(cfg.sizes.front(), cfg.replay_capacity)
{
    if (cfg.batch == 0 || cfg.min_replay < cfg.batch || cfg.target_period == 0) {
        throw std::invalid_argument("DdqnConfig: batch ≥ 1, min_replay ≥ batch, target_period ≥ 1");
    }
}

void DdqnTrainer::observe(const Eigen::VectorXf &s, int action, float reward, const Eigen::VectorXf &s_next)
{
    if (action < 0 || action >= cfg_.sizes.back()) {
        throw std::invalid_argument("observe: action out of range");
    }
    replay_.push(s, action, reward, s_next);
}

bool DdqnTrainer::train_step()
{
    if (replay_.size() < cfg_.min_replay) {
        return false;
    }
    const std::vector<std::size_t> idx = replay_.sample_indices(cfg_.batch, rng_);
    const auto n = static_cast<Eigen::Index>(idx.size());
    const int inputs = cfg_.sizes.front();
    Eigen::MatrixXf s(inputs, n);
    Eigen::MatrixXf s2(inputs, n);
    Eigen::VectorXf r(n);
    std::vector<int> a(idx.size());
    for (Eigen::Index b = 0; b < n; ++b) {
        const std::size_t i = idx[static_cast<std::size_t>(b)];
        s.col(b) = replay_.state(i);
        s2.col(b) = replay_.next_state(i);
        r(b) = replay_.reward(i);
        a[static_cast<std::size_t>(b)] = replay_.action(i);
    }
    const Eigen::VectorXf y = ddqn_targets(online_.predict(s2), target_.predict(s2), r, cfg_.gamma);

    // Eq. 6.6: L = (1/B) Σ (y − Q(s, h))²; ∂L/∂Q(s, h) = 2 (Q − y) / B.
    const Eigen::MatrixXf &q = online_.forward(s);
    Eigen::MatrixXf g = Eigen::MatrixXf::Zero(q.rows(), q.cols());
    float loss = 0.0f;
    for (Eigen::Index b = 0; b < n; ++b) {
        const float e = q(a[static_cast<std::size_t>(b)], b) - y(b);
        loss += e * e;
        g(a[static_cast<std::size_t>(b)], b) = 2.0f * e / static_cast<float>(n);
    }
    last_loss_ = loss / static_cast<float>(n);
    online_.backward(g);
    adam_.step(online_);
    ++steps_;
    if (steps_ % cfg_.target_period == 0) {
        target_ = online_;
    }
    return true;
}

double DdqnTrainer::flops_per_step() const
{
    // Per sample: forward at s' twice (online, target) and at s once, and
    // the backward's two products per layer (∂W, and ∂A for all but the
    // first): 2 FLOPs per multiply-add. Adam's elementwise work is left out.
    const double macs = static_cast<double>(online_.macs_per_sample());
    const double first = static_cast<double>(cfg_.sizes[0]) * static_cast<double>(cfg_.sizes[1]);
    const double per_sample = 3.0 * macs + macs + (macs - first);
    return 2.0 * per_sample * static_cast<double>(cfg_.batch);
}

} // namespace swarmhh::train

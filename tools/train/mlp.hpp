// A fully connected network in floating point for the DDQN trainer
// (chapter 6, Fig. 6.1: 13-64-64-64-64-8, ReLU on the hidden layers, a
// linear output of one Q value per heuristic or action bin): forward over
// a batch with the activations kept, and backward by the chain rule.
// Templated on the scalar so that the gradient test runs in double.
//
// Shapes: layer l maps n_l inputs to n_{l+1} outputs, W_l is n_{l+1} × n_l,
// b_l is n_{l+1}; a batch is a matrix with one column per sample.
//   Z_l = W_l A_{l−1} + b_l,  A_l = ReLU(Z_l) (hidden), A_L = Z_L (output)
// Backward from G = ∂L/∂A_L:
//   ∂L/∂Z_L = G; ∂L/∂W_l = ∂L/∂Z_l · A_{l−1}ᵀ; ∂L/∂b_l = Σ_columns ∂L/∂Z_l;
//   ∂L/∂Z_{l−1} = (W_lᵀ ∂L/∂Z_l) ⊙ [Z_{l−1} > 0]
// Initialisation (not in the thesis): Glorot-uniform weights, limit
// √(6 / (n_l + n_{l+1})), and zero biases, the default of a Keras Dense
// layer, drawn from the trainer's own generator.
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "rng.hpp"

namespace swarmhh::train {

template <typename T>
class Mlp {
public:
    using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
    using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;

    Mlp() = default;

    // sizes = {n_0, ..., n_L}, L ≥ 1; weights from `rng` (Glorot uniform).
    Mlp(const std::vector<int> &sizes, Rng &rng) : sizes_(sizes)
    {
        if (sizes.size() < 2) {
            throw std::invalid_argument("an MLP needs at least an input and an output size");
        }
        for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
            const int in = sizes[l];
            const int out = sizes[l + 1];
            const double limit = std::sqrt(6.0 / static_cast<double>(in + out));
            Matrix w(out, in);
            for (int j = 0; j < in; ++j) { // column-major fill: a fixed order
                for (int i = 0; i < out; ++i) {
                    w(i, j) = static_cast<T>(rng.uniform(-limit, limit));
                }
            }
            w_.push_back(w);
            b_.push_back(Vector::Zero(out));
        }
        zero_grad();
    }

    int layers() const { return static_cast<int>(w_.size()); }
    const std::vector<int> &sizes() const { return sizes_; }
    Matrix &weight(int l) { return w_[l]; }
    const Matrix &weight(int l) const { return w_[l]; }
    Vector &bias(int l) { return b_[l]; }
    const Vector &bias(int l) const { return b_[l]; }
    const Matrix &weight_grad(int l) const { return gw_[l]; }
    const Vector &bias_grad(int l) const { return gb_[l]; }
    Matrix &weight_grad(int l) { return gw_[l]; }
    Vector &bias_grad(int l) { return gb_[l]; }

    // Outputs of batch x (n_0 × B) without keeping activations.
    Matrix predict(const Matrix &x) const
    {
        Matrix a = x;
        for (int l = 0; l < layers(); ++l) {
            Matrix z = (w_[l] * a).colwise() + b_[l];
            a = l + 1 < layers() ? Matrix(z.cwiseMax(T(0))) : z;
        }
        return a;
    }

    // Outputs of batch x, keeping what backward needs.
    const Matrix &forward(const Matrix &x)
    {
        a_.resize(w_.size() + 1);
        z_.resize(w_.size());
        a_[0] = x;
        for (int l = 0; l < layers(); ++l) {
            z_[l] = (w_[l] * a_[l]).colwise() + b_[l];
            a_[l + 1] = l + 1 < layers() ? Matrix(z_[l].cwiseMax(T(0))) : z_[l];
        }
        return a_.back();
    }

    // Activations of layer l (0: the input) from the last forward.
    const Matrix &activation(int l) const { return a_[l]; }

    // Gradients of the loss whose derivative by the last forward's outputs
    // is g (n_L × B), replacing the stored gradients.
    void backward(const Matrix &g)
    {
        Matrix dz = g;
        for (int l = layers() - 1; l >= 0; --l) {
            gw_[l].noalias() = dz * a_[l].transpose();
            gb_[l] = dz.rowwise().sum();
            if (l > 0) {
                Matrix da = w_[l].transpose() * dz;
                dz = da.cwiseProduct((z_[l - 1].array() > T(0)).template cast<T>().matrix());
            }
        }
    }

    void zero_grad()
    {
        gw_.clear();
        gb_.clear();
        for (int l = 0; l < layers(); ++l) {
            gw_.push_back(Matrix::Zero(w_[l].rows(), w_[l].cols()));
            gb_.push_back(Vector::Zero(b_[l].size()));
        }
    }

    // Parameters and the multiply-adds of one sample's forward pass.
    std::size_t parameter_count() const
    {
        std::size_t n = 0;
        for (int l = 0; l < layers(); ++l) {
            n += static_cast<std::size_t>(w_[l].size() + b_[l].size());
        }
        return n;
    }
    std::size_t macs_per_sample() const
    {
        std::size_t n = 0;
        for (int l = 0; l < layers(); ++l) {
            n += static_cast<std::size_t>(w_[l].size());
        }
        return n;
    }

private:
    std::vector<int> sizes_;
    std::vector<Matrix> w_;
    std::vector<Vector> b_;
    std::vector<Matrix> gw_;
    std::vector<Vector> gb_;
    std::vector<Matrix> a_;
    std::vector<Matrix> z_;
};

} // namespace swarmhh::train

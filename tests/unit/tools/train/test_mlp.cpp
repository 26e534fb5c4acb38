// Tests for tools/train/mlp.hpp: every parameter's gradient from backward
// equals a central finite difference of the loss (double precision, a
// 5-7-6-3 network with ReLU kinks well away from the sample points), and
// the shape and initialisation rules (Glorot limit, zero biases, seeded).

#include <cmath>

#include "mlp.hpp"

// cmocka last: its fail() macro would break the C++ headers.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
extern "C" {
#include <cmocka.h>
}

using swarmhh::train::Mlp;
using swarmhh::train::Rng;
using MatD = Mlp<double>::Matrix;

namespace {

// L = Σ c ⊙ f(x): a loss whose gradient by the outputs is c.
double loss(const Mlp<double> &net, const MatD &x, const MatD &c)
{
    return net.predict(x).cwiseProduct(c).sum();
}

void test_backward_matches_finite_differences(void **)
{
    Rng rng(7);
    Mlp<double> net({ 5, 7, 6, 3 }, rng);
    for (int l = 0; l < net.layers(); ++l) { // non-zero biases exercise their gradient
        for (Eigen::Index i = 0; i < net.bias(l).size(); ++i) {
            net.bias(l)(i) = rng.uniform(-0.3, 0.3);
        }
    }
    MatD x(5, 4);
    MatD c(3, 4);
    for (Eigen::Index j = 0; j < x.cols(); ++j) {
        for (Eigen::Index i = 0; i < x.rows(); ++i) x(i, j) = rng.uniform(-1, 1);
        for (Eigen::Index i = 0; i < c.rows(); ++i) c(i, j) = rng.uniform(-1, 1);
    }
    net.forward(x);
    net.backward(c);
    const double h = 1e-6;
    int checked = 0;
    for (int l = 0; l < net.layers(); ++l) {
        for (Eigen::Index i = 0; i < net.weight(l).size(); ++i) {
            const double keep = net.weight(l)(i);
            net.weight(l)(i) = keep + h;
            const double up = loss(net, x, c);
            net.weight(l)(i) = keep - h;
            const double down = loss(net, x, c);
            net.weight(l)(i) = keep;
            const double fd = (up - down) / (2 * h);
            assert_true(std::fabs(fd - net.weight_grad(l)(i)) <= 1e-6 * (1.0 + std::fabs(fd)));
            ++checked;
        }
        for (Eigen::Index i = 0; i < net.bias(l).size(); ++i) {
            const double keep = net.bias(l)(i);
            net.bias(l)(i) = keep + h;
            const double up = loss(net, x, c);
            net.bias(l)(i) = keep - h;
            const double down = loss(net, x, c);
            net.bias(l)(i) = keep;
            const double fd = (up - down) / (2 * h);
            assert_true(std::fabs(fd - net.bias_grad(l)(i)) <= 1e-6 * (1.0 + std::fabs(fd)));
            ++checked;
        }
    }
    assert_int_equal(checked, static_cast<int>(net.parameter_count()));
    assert_int_equal(net.parameter_count(), 5 * 7 + 7 + 7 * 6 + 6 + 6 * 3 + 3);
}

void test_relu_is_on_hidden_layers_only(void **)
{
    Rng rng(1);
    Mlp<double> net({ 1, 1, 1 }, rng);
    net.weight(0)(0, 0) = 1.0;
    net.weight(1)(0, 0) = -2.0;
    net.bias(1)(0) = 0.5;
    MatD x(1, 2);
    x << 3.0, -3.0;
    const MatD y = net.predict(x);
    assert_true(y(0, 0) == -5.5); // −2 · relu(3) + 0.5: the output is linear
    assert_true(y(0, 1) == 0.5);  // relu(−3) = 0
    assert_true(net.forward(x) == y);
}

void test_init_is_glorot_uniform_with_zero_biases_and_seeded(void **)
{
    Rng a(42), b(42), c(43);
    Mlp<float> n1({ 13, 64, 64, 64, 64, 8 }, a);
    Mlp<float> n2({ 13, 64, 64, 64, 64, 8 }, b);
    Mlp<float> n3({ 13, 64, 64, 64, 64, 8 }, c);
    assert_int_equal(n1.macs_per_sample(), 13 * 64 + 3 * 64 * 64 + 64 * 8);
    bool differs = false;
    for (int l = 0; l < n1.layers(); ++l) {
        assert_true(n1.weight(l) == n2.weight(l));
        differs = differs || n1.weight(l) != n3.weight(l);
        const double limit = std::sqrt(6.0 / (n1.sizes()[l] + n1.sizes()[l + 1]));
        assert_true(n1.weight(l).cwiseAbs().maxCoeff() <= limit);
        assert_true(n1.weight(l).cwiseAbs().maxCoeff() > 0.9 * limit);
        assert_true(n1.bias(l).isZero(0.0));
    }
    assert_true(differs);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_backward_matches_finite_differences),
        cmocka_unit_test(test_relu_is_on_hidden_layers_only),
        cmocka_unit_test(test_init_is_glorot_uniform_with_zero_biases_and_seeded),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

// Tests for tools/train/adam.hpp: three steps of one parameter against
// values worked by hand from Kingma & Ba's update with Table 6.1's α, β₁,
// β₂ (and ε̂ = 1e−8), a parameter with zero gradient left where it is, and
// the defaults being Table 6.1's.

#include <cmath>

#include "adam.hpp"

// cmocka last: its fail() macro would break the C++ headers.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
extern "C" {
#include <cmocka.h>
}

using namespace swarmhh::train;

namespace {

void test_three_steps_match_hand_values(void **)
{
    Rng rng(1);
    Mlp<double> net({ 1, 1 }, rng);
    net.weight(0)(0, 0) = 1.0;
    Adam<double> adam(net, AdamConfig{});
    // θ₀ = 1; g = 0.5, −1, 0.25. By hand:
    //  t=1: m = 0.05, v = 0.00025, m̂ = 0.5, v̂ = 0.25: θ = 1 − 0.001 · 0.5 / (0.5 + 1e−8) = 0.99900000002
    //  t=2: m = −0.055, v = 0.00124975, m̂ = −0.289473684, v̂ = 0.625187594: θ = 0.999366103542
    //  t=3: m = −0.0245, v = 0.00131100025, m̂ = −0.090405904, v̂ = 0.437453279: θ = 0.999502794203
    const double grads[3] = { 0.5, -1.0, 0.25 };
    const double expect[3] = { 0.99900000002, 0.9993661035424056, 0.9995027942033897 };
    for (int t = 0; t < 3; ++t) {
        net.weight_grad(0)(0, 0) = grads[t];
        net.bias_grad(0)(0) = 0.0;
        adam.step(net);
        assert_true(std::fabs(net.weight(0)(0, 0) - expect[t]) < 1e-12);
        assert_true(net.bias(0)(0) == 0.0); // zero gradient: m = v = 0, no move
    }
    assert_int_equal(adam.steps(), 3);
}

void test_defaults_are_table_6_1(void **)
{
    const AdamConfig c{};
    assert_true(c.alpha == 0.001);
    assert_true(c.beta1 == 0.9);
    assert_true(c.beta2 == 0.999);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_three_steps_match_hand_values),
        cmocka_unit_test(test_defaults_are_table_6_1),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

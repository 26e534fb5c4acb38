// Tests for tools/train/quantise.cpp: the multiplier's fixed-point form
// against hand values; the reference's requantisation against hand
// integers and against the firmware's over random and edge arguments; and
// the firmware's network (firmware/nn, the blob written here, parsed and
// run there) equal to the reference bit for bit over many random int8
// networks and inputs, saturation and rounding edges included, and over
// all 8192 13-bit states for a quantised Fig. 6.1 network, whose argmax
// agreement with the float network is reported.
extern "C" {
#include "nn_blob.h"
#include "nn_net.h"
}

#include <algorithm>
#include <cmath>
#include <cstring>

#include "quantise.hpp"

// cmocka last: its fail() macro would break the C++ headers.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
extern "C" {
#include <cmocka.h>
}

using namespace swarmhh::train;

namespace {

const char *const kTarget = "exploring,circling,neighbourhood";

void test_multiplier_matches_hand_values(void **)
{
    Multiplier m = quantise_multiplier(0.5);
    assert_int_equal(m.m, 1 << 30);
    assert_int_equal(m.n, 31);
    m = quantise_multiplier(1.0);
    assert_int_equal(m.m, 1 << 30);
    assert_int_equal(m.n, 30);
    m = quantise_multiplier(0.75); // 3 · 2^29 / 2^31
    assert_int_equal(m.m, 3 << 29);
    assert_int_equal(m.n, 31);
    m = quantise_multiplier(1.0 / 3.0); // round(2^32 / 3) = 1431655765 at n = 32
    assert_int_equal(m.m, 1431655765);
    assert_int_equal(m.n, 32);
    m = quantise_multiplier(std::ldexp(1.0, -40)); // below 2^−32: fewer bits, n at 62
    assert_int_equal(m.m, 1 << 22);
    assert_int_equal(m.n, 62);
}

void test_reference_requantize_matches_hand_integers(void **)
{
    assert_int_equal(reference_requantize(3, 1 << 30, 31, false), 2);   // 1.5 → 2
    assert_int_equal(reference_requantize(-3, 1 << 30, 31, false), -1); // −1.5 → −1
    assert_int_equal(reference_requantize(-7, 1 << 30, 32, false), -2); // −1.75 → −2
    assert_int_equal(reference_requantize(-5, 1 << 30, 32, false), -1); // −1.25 → −1
    assert_int_equal(reference_requantize(128, 1 << 30, 30, false), 127);
    assert_int_equal(reference_requantize(-129, 1 << 30, 30, false), -128);
    assert_int_equal(reference_requantize(-1, 1 << 30, 30, true), 0);
}

void test_reference_requantize_equals_the_firmware(void **)
{
    Rng rng(5);
    const int32_t accs[] = { 0, 1, -1, 2, -2, 3, -3, (1 << 30) + (1 << 22), -(1 << 30) - (1 << 22), 4095, -4096 };
    const int32_t mults[] = { 1, 2, 1 << 30, (1 << 30) + 1, INT32_MAX, INT32_MAX - 1, 3 << 29 };
    for (int32_t acc : accs) {
        for (int32_t m : mults) {
            for (int n = 1; n <= 62; ++n) {
                for (int relu = 0; relu < 2; ++relu) {
                    assert_int_equal(reference_requantize(acc, m, static_cast<uint8_t>(n), relu != 0),
                                     nn_requantize(acc, m, static_cast<uint8_t>(n), relu != 0));
                }
            }
        }
    }
    for (int i = 0; i < 200000; ++i) {
        const auto acc = static_cast<int32_t>(static_cast<int64_t>(rng.below(uint64_t{ 1 } << 32)) - (int64_t{ 1 } << 31));
        const int32_t a = std::clamp<int32_t>(acc, -(1 << 30) - (1 << 22), (1 << 30) + (1 << 22));
        const auto m = static_cast<int32_t>(1 + rng.below(INT32_MAX));
        const auto n = static_cast<uint8_t>(1 + rng.below(62));
        const bool relu = (i & 1) != 0;
        assert_int_equal(reference_requantize(a, m, n, relu), nn_requantize(a, m, n, relu));
    }
}

// Runs q on the firmware (its blob written, parsed, forward) and compares
// with the reference on `in`.
struct Firmware {
    std::vector<uint32_t> words;
    nn_net_t net{};
};

void load(const QuantNet &q, Firmware &fw, uint8_t kind = 1)
{
    BlobMeta meta;
    meta.target_kind = kind;
    meta.target = kTarget;
    meta.sequence = 3;
    const std::vector<uint8_t> blob = write_blob(q, meta);
    fw.words.assign((blob.size() + 3) / 4, 0u);
    std::memcpy(fw.words.data(), blob.data(), blob.size());
    const nn_blob_identity_t id{ kind, kTarget, static_cast<uint16_t>(q.layers.front().n_in),
                                 static_cast<uint16_t>(q.layers.back().n_out) };
    nn_blob_header_t h;
    const nn_blob_status_t st =
        nn_blob_parse(reinterpret_cast<const uint8_t *>(fw.words.data()), blob.size(), &id, &fw.net, &h);
    if (st != NN_BLOB_OK) {
        fail_msg("the firmware refuses the writer's blob: %s", nn_blob_status_str(st));
    }
    assert_int_equal(h.sequence, 3);
}

std::vector<int8_t> firmware_forward(const Firmware &fw, const std::vector<int8_t> &in)
{
    std::vector<int8_t> out(nn_net_outputs(&fw.net));
    int8_t scratch[NN_SCRATCH_BYTES_MAX];
    assert_true(nn_net_forward(&fw.net, in.data(), out.data(), scratch, sizeof scratch));
    return out;
}

int draw_size(Rng &rng)
{
    const uint64_t k = rng.below(10);
    if (k == 0) return 1;
    if (k == 1) return 256; // NN_WIDTH_MAX
    return static_cast<int>(1 + rng.below(70));
}

QuantNet random_net(Rng &rng, int n_in, int n_out)
{
    QuantNet q;
    q.per_channel = rng.below(2) == 0;
    const int layers = static_cast<int>(1 + rng.below(4));
    int in = n_in;
    const int edge = static_cast<int>(rng.below(4)); // 0: typical, 1: saturating, 2: half-way rounding, 3: extremes
    for (int l = 0; l < layers; ++l) {
        QuantLayer ql;
        ql.n_in = in;
        ql.n_out = l + 1 == layers ? n_out : draw_size(rng);
        ql.relu = l + 1 < layers;
        for (int i = 0; i < ql.n_in * ql.n_out; ++i) {
            ql.weights.push_back(static_cast<int8_t>(static_cast<int>(rng.below(256)) - 128)); // −128 included
        }
        const int m = q.per_channel ? ql.n_out : 1;
        for (int o = 0; o < ql.n_out; ++o) {
            int32_t b = static_cast<int32_t>(rng.below(20001)) - 10000;
            if (edge == 3) b = (rng.below(2) == 0 ? 1 : -1) * (1 << 30);
            ql.bias.push_back(b);
        }
        for (int c = 0; c < m; ++c) {
            // typical: 127 over three standard deviations of acc (a product of two
            // uniform int8 codes has a deviation of about 5500, a sum of n_in of
            // them √n_in times that); saturating: ×64
            const double typical = 127.0 / (3.0 * 5500.0 * std::sqrt(static_cast<double>(ql.n_in)));
            Multiplier mu = quantise_multiplier(typical * (edge == 1 ? 64.0 : rng.uniform(0.5, 2.0)));
            if (edge == 2) mu = { 1 << 30, static_cast<uint8_t>(31 + rng.below(4)) }; // 2^−1 .. 2^−4: exact halves
            if (edge == 3) {
                mu = rng.below(2) == 0 ? Multiplier{ INT32_MAX, static_cast<uint8_t>(40 + rng.below(23)) }
                                       : Multiplier{ 1, static_cast<uint8_t>(1 + rng.below(8)) };
            }
            ql.multiplier.push_back(mu.m);
            ql.shift.push_back(mu.n);
        }
        q.layers.push_back(std::move(ql));
        in = q.layers.back().n_out;
    }
    return q;
}

void test_firmware_equals_reference_on_random_networks(void **)
{
    Rng rng(2026);
    int saturated = 0, zero = 0, outputs = 0;
    for (int net_i = 0; net_i < 200; ++net_i) {
        const int n_in = draw_size(rng);
        const int n_out = draw_size(rng);
        const QuantNet q = random_net(rng, n_in, n_out);
        Firmware fw;
        load(q, fw, static_cast<uint8_t>(1 + net_i % 2));
        for (int k = 0; k < 12; ++k) {
            std::vector<int8_t> in(static_cast<std::size_t>(n_in));
            for (auto &v : in) {
                const uint64_t pick = rng.below(8);
                v = pick == 0 ? int8_t{ -128 } : pick == 1 ? int8_t{ 127 } : static_cast<int8_t>(static_cast<int>(rng.below(256)) - 128);
            }
            const std::vector<int8_t> ref = reference_forward(q, in);
            const std::vector<int8_t> got = firmware_forward(fw, in);
            assert_int_equal(ref.size(), got.size());
            assert_memory_equal(ref.data(), got.data(), ref.size());
            for (int8_t v : ref) {
                saturated += (v == 127 || v == -128) ? 1 : 0;
                zero += v == 0 ? 1 : 0;
                ++outputs;
            }
        }
    }
    print_message("random networks: %d outputs, %d saturated, %d zero\n", outputs, saturated, zero);
    // The edges were reached (saturation at both ends, ReLU's zeros), and
    // plenty of outputs fell strictly inside the range.
    assert_true(saturated > 0 && zero > 0 && outputs - saturated - zero > outputs / 10);
}

void test_quantised_fig_6_1_network_equals_reference_on_every_state(void **)
{
    Rng rng(17);
    Mlp<float> net({ 13, 64, 64, 64, 64, 8 }, rng);
    for (int l = 0; l < net.layers(); ++l) {
        for (Eigen::Index i = 0; i < net.bias(l).size(); ++i) net.bias(l)(i) = static_cast<float>(rng.uniform(-0.2, 0.2));
    }
    const Eigen::MatrixXf states = all_binary_inputs(13);
    for (int per_channel = 0; per_channel < 2; ++per_channel) {
        QuantOptions opt;
        opt.per_channel = per_channel != 0;
        const QuantNet q = quantise(net, states, opt);
        Firmware fw;
        load(q, fw);
        for (Eigen::Index s = 0; s < states.cols(); ++s) {
            const std::vector<int8_t> in = quantise_input(q, states.col(s));
            assert_true(in[0] == (((s & 1) != 0) ? 127 : 0));
            const std::vector<int8_t> ref = reference_forward(q, in);
            const std::vector<int8_t> got = firmware_forward(fw, in);
            assert_memory_equal(ref.data(), got.data(), ref.size());
        }
        const double agree = argmax_agreement(net, q, states);
        print_message("Fig. 6.1 network, %s: argmax agreement with float %.2f %% of 8192 states\n",
                      per_channel != 0 ? "per channel" : "per layer", 100.0 * agree);
        assert_true(agree > 0.8);
    }
}

// A Q-network's outputs share most of their value (γ = 0.99): the same
// network with 40 added to every output's bias. Uncentred, the int8 grid
// spends its codes on the shared 40 and rounds the differences that pick a
// heuristic to ties; centred (centre_outputs) it agrees with the float
// argmax as the offset-free network does, and the firmware's outputs still
// equal the reference bit for bit.
void test_centred_outputs_keep_the_argmax_under_a_shared_offset(void **)
{
    Rng rng(23);
    Mlp<float> net({ 13, 64, 64, 64, 64, 8 }, rng);
    const int last = net.layers() - 1;
    for (Eigen::Index i = 0; i < net.bias(last).size(); ++i) net.bias(last)(i) += 40.0f;
    const Eigen::MatrixXf states = all_binary_inputs(13);
    QuantOptions plain;
    QuantOptions centred;
    centred.centre_outputs = true;
    const QuantNet qp = quantise(net, states, plain);
    const QuantNet qc = quantise(net, states, centred);
    const double agree_plain = argmax_agreement(net, qp, states);
    const double agree_centred = argmax_agreement(net, qc, states);
    int ties_plain = 0;
    int ties_centred = 0;
    Firmware fw;
    load(qc, fw);
    for (Eigen::Index s = 0; s < states.cols(); ++s) {
        const std::vector<int8_t> in = quantise_input(qc, states.col(s));
        const std::vector<int8_t> oc = reference_forward(qc, in);
        const std::vector<int8_t> got = firmware_forward(fw, in);
        assert_memory_equal(oc.data(), got.data(), oc.size());
        const std::vector<int8_t> op = reference_forward(qp, in);
        const auto top_ties = [](const std::vector<int8_t> &o) {
            const int8_t m = *std::max_element(o.begin(), o.end());
            return static_cast<int>(std::count(o.begin(), o.end(), m)) > 1 ? 1 : 0;
        };
        ties_plain += top_ties(op);
        ties_centred += top_ties(oc);
    }
    print_message("shared offset 40: argmax agreement %.2f %% uncentred (%d states tied at the top), "
                  "%.2f %% centred (%d tied)\n",
                  100.0 * agree_plain, ties_plain, 100.0 * agree_centred, ties_centred);
    assert_true(agree_centred > 0.9);
    assert_true(agree_centred > agree_plain + 0.2);
    assert_true(ties_centred < ties_plain);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_multiplier_matches_hand_values),
        cmocka_unit_test(test_reference_requantize_matches_hand_integers),
        cmocka_unit_test(test_reference_requantize_equals_the_firmware),
        cmocka_unit_test(test_firmware_equals_reference_on_random_networks),
        cmocka_unit_test(test_quantised_fig_6_1_network_equals_reference_on_every_state),
        cmocka_unit_test(test_centred_outputs_keep_the_argmax_under_a_shared_offset),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

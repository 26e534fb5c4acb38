// Post-training quantisation, the integer reference and the blob writer of
// quantise.hpp.
#include "quantise.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

extern "C" {
#include "hh_policy.h" // hh_policy_crc32: the blobs' CRC-32
}

namespace swarmhh::train {

namespace {

constexpr int kActMax = 127;
constexpr int kWeightMax = 127;
constexpr int64_t kBiasMax = int64_t{ 1 } << 30;
constexpr int kShiftMin = 1;
constexpr int kShiftMax = 62;
constexpr double kTwo31 = 2147483648.0;

int64_t floor_div_pow2(int64_t num, int n)
{
    const int64_t d = int64_t{ 1 } << n;
    const int64_t q = num / d; // truncates towards zero
    return (num % d != 0 && num < 0) ? q - 1 : q;
}

double max_abs(const Eigen::MatrixXf &m)
{
    return m.size() == 0 ? 0.0 : static_cast<double>(m.cwiseAbs().maxCoeff());
}

int argmax_col(const Eigen::MatrixXf &q, Eigen::Index b)
{
    Eigen::Index best = 0;
    for (Eigen::Index h = 1; h < q.rows(); ++h) {
        if (q(h, b) > q(best, b)) {
            best = h;
        }
    }
    return static_cast<int>(best);
}

int argmax_s8(const std::vector<int8_t> &q)
{
    int best = 0;
    for (int h = 1; h < static_cast<int>(q.size()); ++h) {
        if (q[h] > q[best]) {
            best = h;
        }
    }
    return best;
}

void put16(std::vector<uint8_t> &b, std::size_t at, uint32_t v)
{
    b[at] = static_cast<uint8_t>(v);
    b[at + 1] = static_cast<uint8_t>(v >> 8);
}

void put32(std::vector<uint8_t> &b, std::size_t at, uint32_t v)
{
    for (int i = 0; i < 4; ++i) {
        b[at + i] = static_cast<uint8_t>(v >> (8 * i));
    }
}

uint32_t f32_bits(float f)
{
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

std::size_t round4(std::size_t n)
{
    return (n + 3) / 4 * 4;
}

} // namespace

Multiplier quantise_multiplier(double real)
{
    if (!(real > 0.0) || !std::isfinite(real)) {
        throw std::invalid_argument("quantise_multiplier: the scale must be positive and finite");
    }
    int e = 0;
    const double f = std::frexp(real, &e); // real = f · 2^e, f in [0.5, 1)
    int n = 31 - e;                        // M = f · 2^31 in [2^30, 2^31)
    int64_t m = std::llround(f * kTwo31);
    if (m == (int64_t{ 1 } << 31)) {       // f rounded up to 1
        m >>= 1;
        --n;
    }
    if (n > kShiftMax) { // a tiny scale: fewer significant bits
        m = std::max<int64_t>(1, std::llround(std::ldexp(real, kShiftMax)));
        n = kShiftMax;
    }
    if (n < kShiftMin) { // a scale ≥ 2^30: the largest the format holds
        m = INT32_MAX;
        n = kShiftMin;
    }
    return { static_cast<int32_t>(m), static_cast<uint8_t>(n) };
}

Eigen::MatrixXf all_binary_inputs(int n)
{
    if (n < 1 || n > 20) {
        throw std::invalid_argument("all_binary_inputs: 1 ≤ n ≤ 20");
    }
    const Eigen::Index count = Eigen::Index{ 1 } << n;
    Eigen::MatrixXf x(n, count);
    for (Eigen::Index c = 0; c < count; ++c) {
        for (int i = 0; i < n; ++i) {
            x(i, c) = ((c >> i) & 1) != 0 ? 1.0f : 0.0f;
        }
    }
    return x;
}

QuantNet quantise(const Mlp<float> &net, const Eigen::MatrixXf &calibration, const QuantOptions &opt)
{
    if (calibration.rows() != net.sizes().front() || calibration.cols() == 0) {
        throw std::invalid_argument("quantise: calibration inputs do not match the network");
    }
    QuantNet q;
    q.per_channel = opt.per_channel;
    q.input_scale = opt.input_scale;
    Eigen::MatrixXf a = calibration;
    double s_in = opt.input_scale;
    for (int l = 0; l < net.layers(); ++l) {
        const bool hidden = l + 1 < net.layers();
        Eigen::MatrixXf w = net.weight(l);
        Eigen::VectorXf b = net.bias(l);
        if (!hidden && opt.centre_outputs && w.rows() > 1) {
            // Q(s, ·) − its mean over the outputs: the same argmax in every
            // state, and the scale spent on the differences alone.
            const Eigen::RowVectorXf w_mean = w.colwise().mean();
            w.rowwise() -= w_mean;
            b.array() -= b.mean();
        }
        Eigen::MatrixXf z = (w * a).colwise() + b;
        Eigen::MatrixXf out = hidden ? Eigen::MatrixXf(z.cwiseMax(0.0f)) : z;
        double s_out = max_abs(out) / kActMax;
        if (!(s_out > 0.0)) {
            s_out = 1.0; // a layer silent on every calibration input: any scale
        }
        QuantLayer ql;
        ql.n_in = static_cast<int>(w.cols());
        ql.n_out = static_cast<int>(w.rows());
        ql.relu = hidden;
        ql.weights.resize(static_cast<std::size_t>(ql.n_in) * ql.n_out);
        const double layer_max = max_abs(w);
        for (int o = 0; o < ql.n_out; ++o) {
            double row_max = opt.per_channel ? static_cast<double>(w.row(o).cwiseAbs().maxCoeff()) : layer_max;
            const double s_w = row_max > 0.0 ? row_max / kWeightMax : 1.0;
            for (int i = 0; i < ql.n_in; ++i) {
                const long c = std::lround(static_cast<double>(w(o, i)) / s_w);
                ql.weights[static_cast<std::size_t>(o) * ql.n_in + i] =
                    static_cast<int8_t>(std::clamp<long>(c, -kWeightMax, kWeightMax));
            }
            const double qb = std::round(static_cast<double>(b(o)) / (s_in * s_w));
            ql.bias.push_back(static_cast<int32_t>(
                std::clamp<double>(qb, static_cast<double>(-kBiasMax), static_cast<double>(kBiasMax))));
            if (opt.per_channel || o == 0) {
                const Multiplier mu = quantise_multiplier(s_in * s_w / s_out);
                ql.multiplier.push_back(mu.m);
                ql.shift.push_back(mu.n);
            }
        }
        q.layers.push_back(std::move(ql));
        a = out;
        s_in = s_out;
    }
    q.output_scale = static_cast<float>(s_in);
    return q;
}

std::vector<int8_t> quantise_input(const QuantNet &q, const Eigen::VectorXf &x)
{
    std::vector<int8_t> in(static_cast<std::size_t>(x.size()));
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        const long c = std::lround(static_cast<double>(x(i)) / static_cast<double>(q.input_scale));
        in[static_cast<std::size_t>(i)] = static_cast<int8_t>(std::clamp<long>(c, -128, 127));
    }
    return in;
}

int8_t reference_requantize(int32_t acc, int32_t m, uint8_t n, bool relu)
{
    const int64_t num = static_cast<int64_t>(acc) * m + (int64_t{ 1 } << (n - 1));
    const int64_t y = floor_div_pow2(num, n);
    const int64_t lo = relu ? 0 : -128;
    return static_cast<int8_t>(std::clamp<int64_t>(y, lo, kActMax));
}

std::vector<int8_t> reference_forward(const QuantNet &q, const std::vector<int8_t> &in)
{
    std::vector<int8_t> a = in;
    for (const QuantLayer &l : q.layers) {
        if (static_cast<int>(a.size()) != l.n_in) {
            throw std::invalid_argument("reference_forward: input size differs from the layer's");
        }
        std::vector<int8_t> out(static_cast<std::size_t>(l.n_out));
        for (int o = 0; o < l.n_out; ++o) {
            int64_t acc = l.bias[static_cast<std::size_t>(o)];
            for (int i = 0; i < l.n_in; ++i) {
                acc += int64_t{ l.weights[static_cast<std::size_t>(o) * l.n_in + i] } * a[static_cast<std::size_t>(i)];
            }
            if (acc > INT32_MAX || acc < INT32_MIN) {
                throw std::logic_error("reference_forward: accumulator outside int32 (blob bounds broken)");
            }
            const std::size_t c = l.multiplier.size() == 1 ? 0 : static_cast<std::size_t>(o);
            out[static_cast<std::size_t>(o)] =
                reference_requantize(static_cast<int32_t>(acc), l.multiplier[c], l.shift[c], l.relu);
        }
        a = std::move(out);
    }
    return a;
}

std::vector<uint8_t> write_blob(const QuantNet &q, const BlobMeta &meta)
{
    const std::size_t layers = q.layers.size();
    if (layers < 1 || layers > 8 || meta.target.empty() || meta.target.size() > 512) {
        throw std::invalid_argument("write_blob: 1 .. 8 layers and a target text of 1 .. 512 bytes");
    }
    const std::size_t header = round4(64 + meta.target.size());
    std::size_t total = header;
    for (const QuantLayer &l : q.layers) {
        const std::size_t m = q.per_channel ? static_cast<std::size_t>(l.n_out) : 1;
        total += round4(static_cast<std::size_t>(l.n_out) * round4(static_cast<std::size_t>(l.n_in)) +
                        4u * static_cast<std::size_t>(l.n_out) + 5u * m);
    }
    total += 4;
    std::vector<uint8_t> b(total, 0);
    std::memcpy(b.data(), "SWHHNNMB", 8);
    put16(b, 8, 1);
    put16(b, 10, static_cast<uint32_t>(header));
    put32(b, 12, static_cast<uint32_t>(total));
    put32(b, 16, meta.sequence);
    b[20] = static_cast<uint8_t>(layers);
    b[21] = meta.target_kind;
    b[22] = q.per_channel ? 2 : 1;
    b[23] = 1; // ReLU on the hidden layers
    put16(b, 24, static_cast<uint32_t>(q.layers.front().n_in));
    for (std::size_t l = 0; l < layers; ++l) {
        put16(b, 26 + 2 * l, static_cast<uint32_t>(q.layers[l].n_out));
    }
    put16(b, 42, static_cast<uint32_t>(meta.target.size()));
    put32(b, 44, f32_bits(q.input_scale));
    put32(b, 48, f32_bits(q.output_scale));
    std::memcpy(b.data() + 64, meta.target.data(), meta.target.size());
    std::size_t at = header;
    for (const QuantLayer &l : q.layers) {
        // nn_dense.h's layout: rows in blocks of 4, a block's rows interleaved
        // word by word (row r's word j at 16·j + 4·r); the last n_out mod 4
        // rows one after another.
        const std::size_t stride = round4(static_cast<std::size_t>(l.n_in));
        const int blocked = l.n_out / 4 * 4;
        for (int o = 0; o < l.n_out; ++o) {
            for (int i = 0; i < l.n_in; ++i) {
                const std::size_t oo = static_cast<std::size_t>(o);
                const std::size_t ii = static_cast<std::size_t>(i);
                const std::size_t where = o < blocked ? (oo - oo % 4) * stride + (ii / 4) * 16 + (oo % 4) * 4 + ii % 4
                                                      : oo * stride + ii;
                b[at + where] = static_cast<uint8_t>(l.weights[oo * static_cast<std::size_t>(l.n_in) + ii]);
            }
        }
        at += static_cast<std::size_t>(l.n_out) * stride;
        for (int32_t v : l.bias) {
            put32(b, at, static_cast<uint32_t>(v));
            at += 4;
        }
        for (int32_t v : l.multiplier) {
            put32(b, at, static_cast<uint32_t>(v));
            at += 4;
        }
        for (uint8_t v : l.shift) {
            b[at++] = v;
        }
        at = round4(at);
    }
    put32(b, total - 4, hh_policy_crc32(b.data(), total - 4));
    return b;
}

double argmax_agreement(const Mlp<float> &net, const QuantNet &q, const Eigen::MatrixXf &x)
{
    const Eigen::MatrixXf qf = net.predict(x);
    Eigen::Index same = 0;
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
        const std::vector<int8_t> qi = reference_forward(q, quantise_input(q, x.col(c)));
        same += argmax_col(qf, c) == argmax_s8(qi) ? 1 : 0;
    }
    return x.cols() == 0 ? 0.0 : static_cast<double>(same) / static_cast<double>(x.cols());
}

} // namespace swarmhh::train

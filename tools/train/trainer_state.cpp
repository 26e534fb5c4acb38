// The DDQN trainer's state file (see trainer_state.hpp).
#include "trainer_state.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

extern "C" {
#include "hh_policy.h"
}

namespace swarmhh::train {
namespace {

constexpr char kMagic[8] = { 'S', 'W', 'H', 'H', 'D', 'D', 'Q', 'N' };
constexpr uint16_t kVersion = 1;
constexpr int kLayersMax = 8;

void put(std::vector<uint8_t> &out, uint64_t v, int bytes)
{
    for (int i = 0; i < bytes; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

template <typename M> void put_floats(std::vector<uint8_t> &out, const M &m)
{
    for (Eigen::Index i = 0; i < m.size(); ++i) {
        uint32_t bits;
        const float f = m.data()[i];
        std::memcpy(&bits, &f, 4);
        put(out, bits, 4);
    }
}

struct Reader {
    const std::vector<uint8_t> &b;
    size_t at = 0;
    uint64_t get(int bytes)
    {
        if (at + static_cast<size_t>(bytes) > b.size()) throw std::invalid_argument("the file is shorter than its shape says");
        uint64_t v = 0;
        for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(b[at + static_cast<size_t>(i)]) << (8 * i);
        at += static_cast<size_t>(bytes);
        return v;
    }
    template <typename M> void floats(M &m)
    {
        for (Eigen::Index i = 0; i < m.size(); ++i) {
            const uint32_t bits = static_cast<uint32_t>(get(4));
            float f;
            std::memcpy(&f, &bits, 4);
            if (!std::isfinite(f)) throw std::invalid_argument("a parameter is not finite");
            m.data()[i] = f;
        }
    }
};

} // namespace

std::string shape_text(const std::vector<int> &sizes)
{
    std::string s;
    for (size_t i = 0; i < sizes.size(); ++i) s += (i ? "-" : "") + std::to_string(sizes[i]);
    return s;
}

std::vector<uint8_t> save_trainer_state(const DdqnTrainer &t, uint32_t sequence)
{
    std::vector<uint8_t> out(kMagic, kMagic + 8);
    const auto &sizes = t.config().sizes;
    put(out, kVersion, 2);
    put(out, sizes.size() - 1, 2);
    for (int n : sizes) put(out, static_cast<uint64_t>(n), 2);
    put(out, t.steps(), 8);
    put(out, t.adam().steps(), 8);
    put(out, sequence, 4);
    for (int l = 0; l < t.online().layers(); ++l) {
        put_floats(out, t.online().weight(l));
        put_floats(out, t.online().bias(l));
        put_floats(out, t.target().weight(l));
        put_floats(out, t.target().bias(l));
        put_floats(out, t.adam().m_weight(l));
        put_floats(out, t.adam().v_weight(l));
        put_floats(out, t.adam().m_bias(l));
        put_floats(out, t.adam().v_bias(l));
    }
    put(out, hh_policy_crc32(out.data(), out.size()), 4);
    return out;
}

void load_trainer_state(DdqnTrainer &t, const std::vector<uint8_t> &bytes, uint32_t *sequence)
{
    if (bytes.size() < 16) throw std::invalid_argument("too short to be a trainer state (" + std::to_string(bytes.size()) + " bytes)");
    if (std::memcmp(bytes.data(), kMagic, 8) != 0) throw std::invalid_argument("not a trainer state (no SWHHDDQN magic)");
    Reader r{ bytes };
    r.at = 8;
    const uint64_t version = r.get(2);
    if (version != kVersion) throw std::invalid_argument("format version " + std::to_string(version) + ", this build reads 1");
    const uint64_t layers = r.get(2);
    if (layers < 1 || layers > kLayersMax) throw std::invalid_argument("layer count " + std::to_string(layers) + " outside 1..8");
    std::vector<int> sizes;
    for (uint64_t i = 0; i <= layers; ++i) sizes.push_back(static_cast<int>(r.get(2)));
    if (sizes != t.config().sizes)
        throw std::invalid_argument("network " + shape_text(sizes) + " differs from the run's " + shape_text(t.config().sizes));
    if (hh_policy_crc32(bytes.data(), bytes.size() - 4) !=
        (static_cast<uint32_t>(bytes[bytes.size() - 4]) | static_cast<uint32_t>(bytes[bytes.size() - 3]) << 8 |
         static_cast<uint32_t>(bytes[bytes.size() - 2]) << 16 | static_cast<uint32_t>(bytes[bytes.size() - 1]) << 24)) {
        // Length first: a short file is reported as short, as policy files are.
        size_t want = r.at + 20;
        for (uint64_t l = 0; l < layers; ++l) want += 4u * 4u * static_cast<size_t>(sizes[l + 1]) * static_cast<size_t>(sizes[l] + 1);
        if (bytes.size() != want + 4)
            throw std::invalid_argument("length " + std::to_string(bytes.size()) + " bytes, the shape needs " + std::to_string(want + 4));
        throw std::invalid_argument("CRC mismatch: the file is corrupted");
    }
    const uint64_t steps = r.get(8);
    const uint64_t adam_steps = r.get(8);
    const uint32_t seq = static_cast<uint32_t>(r.get(4));
    DdqnTrainer copy = t; // all or nothing
    for (int l = 0; l < copy.online().layers(); ++l) {
        r.floats(copy.online_mut().weight(l));
        r.floats(copy.online_mut().bias(l));
        r.floats(copy.target_mut().weight(l));
        r.floats(copy.target_mut().bias(l));
        r.floats(copy.adam().m_weight(l));
        r.floats(copy.adam().v_weight(l));
        r.floats(copy.adam().m_bias(l));
        r.floats(copy.adam().v_bias(l));
    }
    if (r.at + 4 != bytes.size()) throw std::invalid_argument("trailing bytes after the parameters");
    copy.set_steps(steps);
    copy.adam().set_steps(adam_steps);
    t = copy;
    *sequence = seq;
}

} // namespace swarmhh::train

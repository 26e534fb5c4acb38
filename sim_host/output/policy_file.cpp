// Q-learning policy files: naming, atomic writing, and reading through the
// firmware's loader with an error that names the file and the problem.
#include "output/policy_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "output/atomic_file.hpp"
#include "output/format.hpp"
#include "output/model_file.hpp"

namespace swarmhh::sim::output {
namespace {

constexpr const char *kPolicyExtension = ".qpol";

// Offsets of hh_policy.h's table that the messages read when the header
// itself was refused (the loader then gives no parsed header).
constexpr std::size_t kAtVersion = 8;
constexpr std::size_t kAtHeaderBytes = 10;
constexpr std::size_t kAtStateBits = 12;
constexpr std::size_t kAtValueType = 13;
constexpr std::size_t kAtK = 14;
constexpr std::size_t kAtEncodingLen = 44;
constexpr std::size_t kAtSetLen = 46;
constexpr std::size_t kAtTexts = HH_POLICY_FIXED_HEADER_BYTES;

unsigned rd16(const std::vector<std::uint8_t> &b, std::size_t at)
{
    return static_cast<unsigned>(b[at]) | (static_cast<unsigned>(b[at + 1]) << 8);
}

std::string quoted(const std::string &s) { return "'" + s + "'"; }

// The fields the messages need, read from the raw bytes: the fixed header
// is present (the checks before these need no more).
struct RawHeader {
    unsigned version, header_bytes, state_bits, value_type, k, encoding_len, set_len;
    std::string encoding_id;  // empty if the texts are not all there
};

RawHeader raw_header(const std::vector<std::uint8_t> &b)
{
    RawHeader r{rd16(b, kAtVersion), rd16(b, kAtHeaderBytes), b[kAtStateBits], b[kAtValueType], b[kAtK],
                b[kAtEncodingLen],   rd16(b, kAtSetLen),     {}};
    if (kAtTexts + r.encoding_len <= b.size()) {
        r.encoding_id.assign(reinterpret_cast<const char *>(b.data() + kAtTexts), r.encoding_len);
    }
    return r;
}

const char *decay_name(unsigned decay)
{
    switch (decay) {
    case HH_QTABLE_DECAY_MULTIPLICATIVE: return "multiplicative";
    case HH_QTABLE_DECAY_SUBTRACTIVE: return "subtractive";
    default: return "unknown";
    }
}

std::string params_text(float alpha, float gamma, unsigned decay, float epsilon_decay, std::uint32_t period,
                        float epsilon_min)
{
    return "alpha " + fmt_float(alpha) + ", gamma " + fmt_float(gamma) + ", epsilon decay " +
           fmt_float(epsilon_decay) + " " + decay_name(decay) + " every " + std::to_string(period) +
           " iterations, floor " + fmt_float(epsilon_min);
}

std::string params_text(const PolicyHeader &h)
{
    return params_text(h.alpha, h.gamma, h.decay, h.epsilon_decay, h.epsilon_period, h.epsilon_min);
}

std::string params_text(const hh_qtable_config_t &c)
{
    return params_text(c.alpha, c.gamma, static_cast<unsigned>(c.decay), c.epsilon_decay, c.epsilon_period,
                       c.epsilon_min);
}

std::optional<PolicyHeader> inspect(const std::vector<std::uint8_t> &bytes)
{
    hh_policy_header_t h;
    if (hh_policy_inspect(bytes.data(), bytes.size(), &h) != HH_POLICY_OK) return std::nullopt;
    return policy_header(h);
}

// The problem, in words, for a blob the loader refused with `status`;
// `expected` is the run's expectation (nullptr: none, the file's own).
std::string describe(hh_policy_status_t status, const std::vector<std::uint8_t> &bytes,
                     const PolicyExpectation *expected)
{
    const std::string n = std::to_string(bytes.size()) + " bytes";
    const std::optional<PolicyHeader> header = inspect(bytes);
    const bool fixed = bytes.size() >= HH_POLICY_FIXED_HEADER_BYTES;
    const RawHeader raw = fixed ? raw_header(bytes) : RawHeader{};
    switch (status) {
    case HH_POLICY_ERR_TRUNCATED:
        if (!fixed) return "truncated: " + n + ", shorter than the " +
                           std::to_string(HH_POLICY_FIXED_HEADER_BYTES) + "-byte fixed header";
        if (!header) return "truncated: " + n + ", shorter than its " + std::to_string(raw.header_bytes) +
                            "-byte header";
        return "truncated: " + n + " of the " + std::to_string(header->total_bytes) + " its header gives";
    case HH_POLICY_ERR_BAD_MAGIC: return "not a policy file (bad magic)";
    case HH_POLICY_ERR_VERSION:
        return "format version " + std::to_string(raw.version) + "; this build reads version " +
               std::to_string(HH_POLICY_VERSION);
    case HH_POLICY_ERR_HEADER_FIELD:
        return "malformed header: text lengths " + std::to_string(raw.encoding_len) + " and " +
               std::to_string(raw.set_len) + " outside 1.." + std::to_string(HH_POLICY_ENCODING_MAX) +
               " and 1.." + std::to_string(HH_POLICY_SET_MAX);
    case HH_POLICY_ERR_HEADER_LENGTH:
        return "malformed header: its header length field says " + std::to_string(raw.header_bytes) +
               " bytes, its text lengths give another";
    case HH_POLICY_ERR_RESERVED: return "malformed header: a reserved or padding byte is not zero";
    case HH_POLICY_ERR_ENCODING:
        if (expected == nullptr)
            return "state encoding " + quoted(raw.encoding_id) + " has " + std::to_string(raw.state_bits) +
                   " state bits; this build's tables have " + std::to_string(HH_QTABLE_STATE_BITS);
        return "state encoding " + quoted(raw.encoding_id) + " (" + std::to_string(raw.state_bits) +
               " bits) differs from the run's " + quoted(expected->encoding_id) + " (" +
               std::to_string(expected->state_bits) + " bits)";
    case HH_POLICY_ERR_VALUE_TYPE:
        return "value type code " + std::to_string(raw.value_type) + " is not f32 (code " +
               std::to_string(HH_POLICY_VALUE_F32) + "), what the tables hold";
    case HH_POLICY_ERR_HEURISTIC_COUNT:
        if (header && expected != nullptr)
            return std::to_string(header->heuristics) + " heuristics, the run has " +
                   std::to_string(expected->heuristics);
        return std::to_string(raw.k) + " heuristics, outside 1.." + std::to_string(HH_QTABLE_HEURISTICS_MAX);
    case HH_POLICY_ERR_LENGTH:
        return n + ", " + std::to_string(bytes.size() - (header ? header->total_bytes : 0)) +
               " after the end its header gives (" + std::to_string(header ? header->total_bytes : 0) +
               " bytes)";
    case HH_POLICY_ERR_CRC: return "bad CRC: the file is corrupted";
    case HH_POLICY_ERR_HEURISTIC_SET:
        return "heuristic set " + quoted(header ? header->heuristic_set : std::string()) +
               " differs from the run's " + quoted(expected ? expected->heuristic_set : std::string());
    case HH_POLICY_ERR_NON_FINITE: return "a stored value is NaN or infinite";
    case HH_POLICY_ERR_PARAMS:
        return "learner parameters (" + (header ? params_text(*header) : std::string()) +
               ") differ from the run's (" + (expected ? params_text(expected->config) : std::string()) + ")";
    case HH_POLICY_ERR_RANGE:
        return "epsilon " + (header ? fmt_float(header->epsilon) : std::string()) + " outside [" +
               (header ? fmt_float(header->epsilon_min) : std::string()) + ", 1]";
    default: return std::string("rejected: ") + hh_policy_status_str(status);
    }
}

std::string problem(const std::string &path, const std::string &what) { return "policy " + path + ": " + what; }

bool read_bytes(const std::string &path, std::vector<std::uint8_t> &bytes, std::string &why)
{
    std::optional<std::vector<std::uint8_t>> got = read_bytes_file(path, why);
    if (got) bytes = std::move(*got);
    return got.has_value();
}

// The identity of an expectation, if its texts can be C strings.
std::optional<hh_policy_identity_t> identity_of(const PolicyExpectation &e)
{
    if (e.state_bits > UINT8_MAX || e.encoding_id.find('\0') != std::string::npos ||
        e.heuristic_set.find('\0') != std::string::npos)
        return std::nullopt;
    return hh_policy_identity_t{e.encoding_id.c_str(), static_cast<std::uint8_t>(e.state_bits),
                                e.heuristic_set.c_str()};
}

// hh_policy_load of `bytes` into a fresh table of the expectation's shape.
PolicyRead load(const std::string &path, std::vector<std::uint8_t> bytes, const PolicyExpectation &e,
                const PolicyExpectation *shown)
{
    PolicyRead r;
    const std::optional<hh_policy_identity_t> id = identity_of(e);
    if (e.heuristics < 1 || e.heuristics > HH_QTABLE_HEURISTICS_MAX || !id ||
        hh_policy_size(static_cast<std::uint8_t>(e.heuristics), &*id) == 0) {
        r.error = problem(path, "cannot check it: the run's policy identity or heuristic count (" +
                                    std::to_string(e.heuristics) + ") is invalid");
        return r;
    }
    const auto k = static_cast<std::uint8_t>(e.heuristics);
    LoadedPolicy p;
    p.q.resize(HH_QTABLE_VALUES(k));
    p.visits.resize(HH_QTABLE_STATES);
    hh_qtable_t t;
    if (!hh_qtable_init(&t, &e.config, k, p.q.data(), p.q.size(), p.visits.data(), p.visits.size())) {
        r.error = problem(path, "cannot check it: the run's learner configuration (" + params_text(e.config) +
                                    ") is invalid");
        return r;
    }
    const hh_policy_status_t status = hh_policy_load(&t, &*id, bytes.data(), bytes.size());
    r.status = status;
    if (status != HH_POLICY_OK) {
        r.error = problem(path, describe(status, bytes, shown));
        return r;
    }
    p.header = *inspect(bytes);
    p.blob = std::move(bytes);
    r.policy = std::move(p);
    return r;
}

}  // namespace

std::string policy_file_name(unsigned robot_id) { return "robot_" + std::to_string(robot_id) + kPolicyExtension; }

std::string policy_file_path(const std::string &dir, unsigned robot_id)
{
    if (dir.empty()) return policy_file_name(robot_id);
    return (dir.back() == '/' ? dir : dir + "/") + policy_file_name(robot_id);
}

PolicyHeader policy_header(const hh_policy_header_t &h)
{
    PolicyHeader p;
    p.version = h.version;
    p.header_bytes = h.header_bytes;
    p.state_bits = h.state_bits;
    p.value_type = h.value_type;
    p.heuristics = h.k;
    p.decay = h.decay;
    p.alpha = h.alpha;
    p.gamma = h.gamma;
    p.epsilon_decay = h.epsilon_decay;
    p.epsilon_period = h.epsilon_period;
    p.epsilon_min = h.epsilon_min;
    p.epsilon = h.epsilon;
    p.iterations = h.iterations;
    p.encoding_id.assign(h.encoding_id, h.encoding_len);
    p.heuristic_set.assign(h.heuristic_set, h.set_len);
    p.total_bytes = h.total_bytes;
    return p;
}

std::size_t LoadedPolicy::states_visited() const
{
    std::size_t n = 0;
    for (std::uint16_t v : visits) n += v > 0 ? 1 : 0;
    return n;
}

std::vector<std::uint8_t> policy_blob(const hh_qtable_t &t, const PolicyExpectation &identity)
{
    const std::optional<hh_policy_identity_t> id = identity_of(identity);
    const std::size_t size = id ? hh_policy_size(t.k, &*id) : 0;
    std::vector<std::uint8_t> blob(size);
    std::size_t len = 0;
    const hh_policy_status_t status =
        id ? hh_policy_save(&t, &*id, blob.data(), blob.size(), &len) : HH_POLICY_ERR_ARG;
    if (status != HH_POLICY_OK)
        throw std::invalid_argument(std::string("cannot save a policy: ") + hh_policy_status_str(status));
    return blob;
}

void write_policy_file(const std::string &path, const std::vector<std::uint8_t> &blob)
{
    const std::optional<PolicyHeader> header = inspect(blob);
    if (!header || header->total_bytes != blob.size())
        throw std::invalid_argument("write_policy_file " + path + ": the bytes are not a whole policy blob");
    const std::size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    write_file_atomic(dir, name, std::string(blob.begin(), blob.end()));
}

PolicyRead read_policy_file(const std::string &path, const PolicyExpectation &expected)
{
    std::vector<std::uint8_t> bytes;
    std::string why;
    if (!read_bytes(path, bytes, why)) return PolicyRead{std::nullopt, problem(path, why), std::nullopt};
    return load(path, std::move(bytes), expected, &expected);
}

PolicyRead read_policy_file(const std::string &path)
{
    std::vector<std::uint8_t> bytes;
    std::string why;
    if (!read_bytes(path, bytes, why)) return PolicyRead{std::nullopt, problem(path, why), std::nullopt};
    hh_policy_header_t h;
    const hh_policy_status_t status = hh_policy_inspect(bytes.data(), bytes.size(), &h);
    if (status != HH_POLICY_OK) return PolicyRead{std::nullopt, problem(path, describe(status, bytes, nullptr)), status};
    // Expect the file's own identity and k; first with Table 5.2's
    // parameters, so that the loader's order decides what is reported (a
    // corrupted parameter is a bad CRC, not a strange configuration), then,
    // if only the parameters differ, with the file's own.
    const PolicyHeader header = policy_header(h);
    PolicyExpectation own{header.encoding_id, header.state_bits, header.heuristic_set, header.heuristics,
                          hh_qtable_default_config()};
    PolicyRead r = load(path, bytes, own, nullptr);
    if (r.status != HH_POLICY_ERR_PARAMS) return r;
    if (header.decay >= HH_QTABLE_DECAY_COUNT) {
        r.error = problem(path, "learner parameters out of range: unknown decay mode " + std::to_string(header.decay));
        return r;
    }
    own.config.alpha = header.alpha;
    own.config.gamma = header.gamma;
    own.config.epsilon_decay = header.epsilon_decay;
    own.config.epsilon_period = header.epsilon_period;
    own.config.decay = static_cast<hh_qtable_decay_t>(header.decay);
    own.config.epsilon_min = header.epsilon_min;
    own.config.epsilon0 = 1.0f;  // any valid ε0: the stored ε replaces it
    hh_qtable_t probe;
    std::vector<float> q(HH_QTABLE_VALUES(1));
    std::vector<std::uint16_t> visits(HH_QTABLE_STATES);
    if (!hh_qtable_init(&probe, &own.config, 1, q.data(), q.size(), visits.data(), visits.size())) {
        r.error = problem(path, "learner parameters out of range (" + params_text(header) + ")");
        return r;
    }
    return load(path, std::move(bytes), own, nullptr);
}

}  // namespace swarmhh::sim::output

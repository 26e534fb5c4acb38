// The in-process DDQN host of one simulated robot (see sim/dqn_host.hpp).
#include "sim/dqn_host.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "quantise.hpp"

namespace swarmhh::sim {
namespace {

constexpr int kStateBits = 13;  // Table 5.1

// All 2^13 states: the default calibration set (quantise.hpp), built once.
const Eigen::MatrixXf &calibration()
{
    static const Eigen::MatrixXf all = train::all_binary_inputs(kStateBits);
    return all;
}

}  // namespace

Eigen::VectorXf dqn_state_input(uint16_t state, int bits)
{
    Eigen::VectorXf v(bits);
    for (int i = 0; i < bits; ++i) v(i) = ((state >> i) & 1u) != 0u ? 1.0f : 0.0f;
    return v;
}

std::vector<std::vector<uint8_t>> dqn_model_chunks(uint16_t robot_id, uint32_t sequence,
                                                   const std::vector<uint8_t> &blob)
{
    const size_t data_max = SWARMHH_MODEL_MODEL_CHUNK_T_DATA_MAX;
    if (blob.empty() || blob.size() > static_cast<size_t>(SWARMHH_MODEL_MODEL_CHUNK_T_TOTAL_MAX) || sequence < 1 ||
        sequence > 0x7FFFFFFFu)
        throw std::invalid_argument("dqn_model_chunks: a blob of 1 .. 65536 bytes and a sequence >= 1");
    std::vector<std::vector<uint8_t>> out;
    for (size_t off = 0; off < blob.size(); off += data_max) {
        swarmhh_model_model_chunk_t c{};
        c.robot_id = static_cast<int16_t>(robot_id);
        c.sequence = static_cast<int32_t>(sequence);
        c.total_bytes = static_cast<int32_t>(blob.size());
        c.offset = static_cast<int32_t>(off);
        const size_t n = std::min(data_max, blob.size() - off);
        c.length = static_cast<int16_t>(n);
        std::memcpy(c.data, blob.data() + off, n);
        std::vector<uint8_t> bytes(PROTO_PAYLOAD_MAX);
        size_t len = 0;
        if (proto_payload_encode(PROTO_TYPE_MODEL_CHUNK, &c, bytes.data(), bytes.size(), &len) != PROTO_FRAME_OK)
            throw std::logic_error("dqn_model_chunks: the codec refused a chunk");
        bytes.resize(len);
        out.push_back(std::move(bytes));
    }
    return out;
}

namespace {

train::DdqnConfig trainer_config(int outputs, uint64_t seed)
{
    train::DdqnConfig c = train::ddqn_default_config();  // Table 6.1
    c.sizes.back() = outputs;
    c.seed = seed;
    return c;
}

}  // namespace

DqnHost::DqnHost(uint16_t robot_id, uint8_t target_kind, std::string target, int outputs, uint64_t seed,
                 const DqnTrainingConfig &cfg)
    : robot_id_(robot_id), target_kind_(target_kind), target_(std::move(target)), cfg_(cfg),
      trainer_(trainer_config(outputs, seed))
{
    if (cfg_.blob_period_steps == 0) throw std::invalid_argument("DqnTrainingConfig: blob_period_steps >= 1");
}

std::vector<uint8_t> DqnHost::blob(uint32_t sequence) const
{
    train::QuantOptions opt;
    opt.per_channel = cfg_.per_channel;
    opt.centre_outputs = cfg_.centre_outputs;
    const train::QuantNet q = train::quantise(trainer_.online(), calibration(), opt);
    train::BlobMeta meta;
    meta.target_kind = target_kind_;
    meta.target = target_;
    meta.sequence = sequence;
    return train::write_blob(q, meta);
}

void DqnHost::on_transition(const swarmhh_telemetry_dqn_transition_t &t, std::vector<std::vector<uint8_t>> &out)
{
    const int outputs = trainer_.config().sizes.back();
    if (static_cast<uint16_t>(t.robot_id) != robot_id_ || t.choice < 0 || t.choice >= outputs) {
        counters_.refused++;
        return;
    }
    counters_.transitions++;
    // A held stretch of n iterations is n stored experiences and n steps,
    // as the Q controller applies its one target once per iteration.
    const int copies = cfg_.stretch_per_iteration ? std::clamp<int>(t.stretch, 1, kStretchCopiesMax) : 1;
    const Eigen::VectorXf s = dqn_state_input(static_cast<uint16_t>(t.state), kStateBits);
    const Eigen::VectorXf s_next = dqn_state_input(static_cast<uint16_t>(t.next_state), kStateBits);
    for (int c = 0; c < copies; ++c) {
        trainer_.observe(s, t.choice, t.reward * cfg_.reward_scale, s_next);  // line 18
        if (!trainer_.train_step()) continue;                                 // lines 19-21
        counters_.steps++;
        if (counters_.steps % cfg_.blob_period_steps == 0) send_blob(out);
    }
}

void DqnHost::send_blob(std::vector<std::vector<uint8_t>> &out)
{
    sequence_++;
    const std::vector<std::vector<uint8_t>> msgs = dqn_model_chunks(robot_id_, sequence_, blob(sequence_));
    counters_.blobs++;
    counters_.chunks += msgs.size();
    out.insert(out.end(), msgs.begin(), msgs.end());
}

bool DqnHost::on_start(std::vector<std::vector<uint8_t>> &out)
{
    if (!cfg_.initial_model || sequence_ != 0) return false;  // random first choices, or a model was loaded
    send_blob(out);
    return true;
}

}  // namespace swarmhh::sim

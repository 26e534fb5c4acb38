/* The DQN controllers' model, model channel and ε-greedy choice (see
 * controller/dqn_learner.h). */
#include "controller/dqn_learner.h"

#include <string.h>

#include "controller/q.h"
#include "hh/hh_qtable.h"
#include "hh/hh_random.h"
#include "nn_net.h"
#include "perception/q_state.h"
#include "swarmhh/proto/payload.h"

_Static_assert(CTRL_DQN_BLOB_MAX % 4u == 0u && CTRL_DQN_TEXT_MAX % 4u == 0u, "word-aligned buffers");
_Static_assert(CTRL_DQN_TEXT_MAX == NN_BLOB_TARGET_MAX, "the identity's text is a blob's target");
_Static_assert(CTRL_DQN_OUTPUTS_MAX == SWARMHH_TELEMETRY_DQN_TRANSITION_T_CHOICES_MAX,
               "a transition names any output");
_Static_assert(CTRL_DQN_BLOB_MAX <= SWARMHH_MODEL_MODEL_CHUNK_T_TOTAL_MAX, "the wire carries every blob");
_Static_assert(HAL_MODEL_MESSAGE_MAX >= PROTO_PAYLOAD_MAX, "a model message holds a chunk's payload");

#define DQN_INPUT_ONE 127 /* input code of a set state bit: s_x = 1/127 (tools/train/quantise.hpp) */

bool ctrl_dqn_learner_fits(const ctrl_env_t *env)
{
    return env->q != NULL && env->storage.model != NULL && env->storage.model_words >= CTRL_DQN_STORAGE_WORDS &&
           env->sense != NULL && env->neighbours != NULL;
}

bool ctrl_dqn_learner_init(ctrl_dqn_learner_t *l, const ctrl_env_t *env, uint8_t target_kind, const char *text,
                           uint8_t k)
{
    memset(l, 0, sizeof *l);
    const size_t len = strlen(text);
    if (k < 1u || k > CTRL_DQN_OUTPUTS_MAX || len + 1u > CTRL_DQN_TEXT_MAX) {
        return false;
    }
    uint32_t *words = env->storage.model;
    const size_t blob_words = CTRL_DQN_BLOB_MAX / 4u;
    char *stored = (char *)(words + 3u * blob_words);
    memcpy(stored, text, len + 1u);
    l->assembly = (uint8_t *)(words + 2u * blob_words);
    l->self = hal_robot_id(env->hal);
    l->k = k;
    l->epsilon = env->q->table.epsilon0; /* Table 5.2 */
    const nn_blob_identity_t id = { .target_kind = target_kind,
                                    .target = stored,
                                    .n_in = (uint16_t)Q_STATE_BITS,
                                    .n_out = k };
    return nn_model_init(&l->model, &id, words, words + blob_words, CTRL_DQN_BLOB_MAX);
}

static void drop_partial(ctrl_dqn_learner_t *l)
{
    if (l->rx_next > 0) {
        l->counters.blobs_dropped++;
    }
    l->rx_next = 0;
}

static nn_blob_status_t refuse(ctrl_dqn_learner_t *l)
{
    l->counters.chunks_refused++;
    drop_partial(l);
    return NN_BLOB_OK;
}

nn_blob_status_t ctrl_dqn_learner_receive(ctrl_dqn_learner_t *l, const uint8_t *msg, size_t len)
{
    proto_msg_t m;
    if (proto_payload_decode(PROTO_TYPE_MODEL_CHUNK, msg, len, &m) != PROTO_FRAME_OK) {
        return refuse(l); /* fields checked there: lengths, offsets, zero tail */
    }
    const swarmhh_model_model_chunk_t *c = &m.model_chunk;
    if ((uint16_t)c->robot_id != l->self) {
        l->counters.chunks_refused++; /* another robot's: our blob in progress is not disturbed */
        return NN_BLOB_OK;
    }
    if (c->offset == 0) {
        drop_partial(l); /* a first chunk starts a new blob */
        if ((uint32_t)c->total_bytes > CTRL_DQN_BLOB_MAX) {
            l->counters.chunks_refused++;
            return NN_BLOB_OK;
        }
        l->rx_sequence = c->sequence;
        l->rx_total = c->total_bytes;
    } else if (l->rx_next == 0 || c->offset != l->rx_next || c->sequence != l->rx_sequence ||
               c->total_bytes != l->rx_total) {
        return refuse(l);
    }
    memcpy(l->assembly + c->offset, c->data, (size_t)c->length);
    l->counters.chunks++;
    l->rx_next = c->offset + c->length;
    if (l->rx_next < l->rx_total) {
        return NN_BLOB_OK;
    }
    l->rx_next = 0;
    l->counters.blobs_offered++;
    return nn_model_offer(&l->model, l->assembly, (size_t)l->rx_total); /* a rejection is counted there */
}

void ctrl_dqn_learner_between_ticks(ctrl_dqn_learner_t *l, const ctrl_env_t *env)
{
    (void)nn_model_commit(&l->model);
    uint8_t buf[HAL_MODEL_MESSAGE_MAX];
    size_t len;
    while ((len = hal_model_receive(env->hal, buf, sizeof buf)) > 0u) {
        (void)ctrl_dqn_learner_receive(l, buf, len);
    }
}

uint8_t ctrl_dqn_learner_greedy(const ctrl_dqn_learner_t *l, uint16_t s, uint32_t tie_word)
{
    const nn_net_t *net = nn_model_current(&l->model);
    if (net == NULL) {
        return l->k;
    }
    int8_t in[Q_STATE_BITS];
    int8_t out[CTRL_DQN_OUTPUTS_MAX];
    int8_t scratch[NN_SCRATCH_BYTES_MAX];
    nn_input_from_bits(s, (uint16_t)Q_STATE_BITS, DQN_INPUT_ONE, in);
    if (!nn_net_forward(net, in, out, scratch, sizeof scratch)) {
        return l->k; /* not reached: the holder checked the shape */
    }
    /* The largest output; equal int8 outputs (a quantisation step apart in
     * the float network or less) tie, and the tie goes uniformly to one of
     * them, as hh_qtable_greedy breaks Q's: the lowest index would favour
     * the set's first heuristics in every state the int8 grid cannot
     * resolve. */
    const uint16_t top = nn_argmax_s8(out, l->k);
    uint8_t ties = 0u;
    for (uint8_t h = 0; h < l->k; ++h) {
        ties = (uint8_t)(ties + (out[h] == out[top] ? 1u : 0u));
    }
    uint8_t nth = hh_random_select(tie_word, ties);
    for (uint8_t h = 0; h < l->k; ++h) {
        if (out[h] == out[top]) {
            if (nth == 0u) {
                return h;
            }
            nth--;
        }
    }
    return (uint8_t)top; /* not reached: top is among the ties */
}

uint8_t ctrl_dqn_learner_select(ctrl_dqn_learner_t *l, uint16_t s, uint32_t random_word)
{
    uint32_t index_word = 0u;
    const bool explore = hh_qtable_explores(l->epsilon, random_word, &index_word);
    const uint8_t greedy = explore ? l->k : ctrl_dqn_learner_greedy(l, s, index_word);
    if (greedy < l->k) {
        l->counters.greedy_choices++;
        return greedy;
    }
    if (nn_model_current(&l->model) == NULL) {
        l->counters.random_choices++;
    }
    return hh_random_select(index_word, l->k); /* explore, or no network yet */
}

void ctrl_dqn_learner_learnt(ctrl_dqn_learner_t *l, const ctrl_env_t *env, uint16_t n)
{
    for (uint16_t i = 0u; i < n && l->iterations < UINT32_MAX; ++i) {
        l->iterations++;
        l->epsilon = hh_qtable_epsilon_after(&env->q->table, l->epsilon, l->iterations);
    }
}

uint32_t ctrl_dqn_learner_sequence(const ctrl_dqn_learner_t *l) { return nn_model_sequence(&l->model); }

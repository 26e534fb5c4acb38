/* The Cortex-M4 check image of the DQN inference: the
 * compiled-in model (board_nn_model.c, written by the host trainer's
 * tools) is validated by the firmware's nn_blob_parse, run by its
 * nn_net_forward on the board's DSP path over all 8192 13-bit states, and
 * its int8 outputs compared with the host integer reference's (their
 * FNV-1a over every state, and the first four states in full). Prints the
 * verdict over semihosting; exits 0 if every output is equal, 1 if not. */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "board_nn_model.h"
#include "console.h"
#include "fmt.h"
#include "nn_blob.h"
#include "nn_net.h"
#include "startup.h"

#define NN_CHECK_STATES 8192u /* 2^13: every state of Table 5.1 */

static void print_outputs(uint32_t state, const int8_t *out, const int8_t *expected)
{
    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, "state ");
    fmt_u32(&line, state);
    fmt_str(&line, ": q =");
    for (unsigned k = 0; k < BOARD_NN_MODEL_OUTPUTS; ++k) {
        fmt_char(&line, ' ');
        fmt_i32(&line, out[k]);
    }
    fmt_str(&line, memcmp(out, expected, BOARD_NN_MODEL_OUTPUTS) == 0 ? " (= reference)" : " (REFERENCE DIFFERS)");
    fmt_str(&line, ", argmax ");
    fmt_u32(&line, nn_argmax_s8(out, BOARD_NN_MODEL_OUTPUTS));
    console_line(&line);
}

int main(void)
{
    const nn_blob_identity_t id = { NN_BLOB_TARGET_HEURISTICS, BOARD_NN_MODEL_TARGET, BOARD_NN_MODEL_INPUTS,
                                    BOARD_NN_MODEL_OUTPUTS };
    nn_net_t net;
    nn_blob_header_t h;
    const nn_blob_status_t st =
        nn_blob_parse((const uint8_t *)board_nn_model_words, BOARD_NN_MODEL_BYTES, &id, &net, &h);
    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, "nn check: model blob ");
    fmt_u32(&line, BOARD_NN_MODEL_BYTES);
    fmt_str(&line, " B, sequence ");
    fmt_u32(&line, st == NN_BLOB_OK ? h.sequence : 0u);
    fmt_str(&line, ": ");
    fmt_str(&line, nn_blob_status_str(st));
    fmt_str(&line, "; kernel path ");
    fmt_str(&line, nn_dense_path());
    console_line(&line);
    if (st != NN_BLOB_OK) {
        return BOARD_EXIT_CHECK_FAILED;
    }
    int8_t scratch[NN_SCRATCH_BYTES_MAX];
    uint32_t fnv = BOARD_NN_FNV_OFFSET;
    bool first_equal = true;
    for (uint32_t s = 0; s < NN_CHECK_STATES; ++s) {
        int8_t in[BOARD_NN_MODEL_INPUTS];
        int8_t out[BOARD_NN_MODEL_OUTPUTS];
        nn_input_from_bits(s, BOARD_NN_MODEL_INPUTS, BOARD_NN_MODEL_INPUT_ONE, in);
        if (!nn_net_forward(&net, in, out, scratch, sizeof scratch)) {
            console_str("nn check: forward refused the network");
            return BOARD_EXIT_CHECK_FAILED;
        }
        for (unsigned k = 0; k < BOARD_NN_MODEL_OUTPUTS; ++k) {
            fnv = (fnv ^ (uint8_t)out[k]) * BOARD_NN_FNV_PRIME;
        }
        if (s < BOARD_NN_MODEL_SHOWN) {
            print_outputs(s, out, board_nn_model_first_outputs[s]);
            first_equal = first_equal && memcmp(out, board_nn_model_first_outputs[s], BOARD_NN_MODEL_OUTPUTS) == 0;
        }
    }
    const bool equal = first_equal && fnv == board_nn_model_outputs_fnv1a;
    fmt_init(&line);
    fmt_str(&line, "nn check: outputs of ");
    fmt_u32(&line, NN_CHECK_STATES);
    fmt_str(&line, " states, FNV-1a ");
    fmt_hex32(&line, fnv);
    fmt_str(&line, equal ? ": equal to the host reference" : ": DIFFERENT from the host reference ");
    if (!equal) {
        fmt_hex32(&line, board_nn_model_outputs_fnv1a);
    }
    console_line(&line);
    return equal ? BOARD_EXIT_OK : BOARD_EXIT_CHECK_FAILED;
}

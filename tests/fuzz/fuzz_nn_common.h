/* What fuzz_nn_blob and its seed writer share: the identity blobs are
 * offered under (13 inputs, 8 outputs, a heuristic set), the model
 * buffers' size, and the offsets the mutator repairs. */
#ifndef SWARMHH_TESTS_FUZZ_FUZZ_NN_COMMON_H
#define SWARMHH_TESTS_FUZZ_FUZZ_NN_COMMON_H

#include "nn_blob.h"

#define FUZZ_NN_TARGET "exploring,circling,neighbourhood"
#define FUZZ_NN_IN 13u
#define FUZZ_NN_OUT 8u
#define FUZZ_NN_BUF_BYTES 20480u /* Fig. 6.1's 16 300 B blob and room */
/* Offsets from nn_blob.h's table that the mutator repairs. */
#define FUZZ_NN_AT_HEADER_BYTES 10u
#define FUZZ_NN_AT_TOTAL_BYTES 12u
#define FUZZ_NN_AT_TARGET_LEN 42u

static inline nn_blob_identity_t fuzz_nn_identity(void)
{
    return (nn_blob_identity_t){ NN_BLOB_TARGET_HEURISTICS, FUZZ_NN_TARGET, FUZZ_NN_IN, FUZZ_NN_OUT };
}

#endif /* SWARMHH_TESTS_FUZZ_FUZZ_NN_COMMON_H */

/* The int8 MLP: a stack of dense layers (nn_dense.h) whose shape is data
 * (a validated model blob, nn_blob.h, fills an nn_net_t), run layer by
 * layer over two caller-provided activation buffers. Fig. 6.1's network,
 * 13-64-64-64-64-8 with ReLU on the hidden layers, is the default the
 * trainer exports; nothing here fixes it. Domain-free: inputs and outputs
 * are int8 vectors; what the inputs encode and what the outputs rank (the
 * heuristics or action bins a blob names) is the caller's business. */
#ifndef SWARMHH_FIRMWARE_NN_NN_NET_H
#define SWARMHH_FIRMWARE_NN_NN_NET_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "nn_dense.h"

#define NN_LAYERS_MAX 8u /* dense layers in a network */
/* Activation scratch nn_net_forward needs: two buffers of the widest
 * layer's padded width. NN_SCRATCH_BYTES_MAX fits every valid network. */
#define NN_SCRATCH_BYTES(width) (2u * NN_STRIDE(width))
#define NN_SCRATCH_BYTES_MAX NN_SCRATCH_BYTES(NN_WIDTH_MAX)

typedef struct nn_net {
    uint8_t layers;                    /* 1 .. NN_LAYERS_MAX */
    nn_dense_t layer[NN_LAYERS_MAX];   /* layer[l].n_out == layer[l+1].n_in */
} nn_net_t;

/* Inputs and outputs of the network (0 for a network with no layers). */
uint16_t nn_net_inputs(const nn_net_t *net);
uint16_t nn_net_outputs(const nn_net_t *net);
/* Scratch bytes nn_net_forward needs for this network. */
size_t nn_net_scratch_bytes(const nn_net_t *net);

/* out[0 .. outputs−1] = the network of in[0 .. inputs−1], every layer on
 * nn_dense_s8's path. scratch[0 .. scratch_bytes−1] holds the activations
 * (its contents before and after mean nothing). False, with nothing
 * written to out, for a NULL pointer, a network without layers or
 * scratch_bytes < nn_net_scratch_bytes(net). */
bool nn_net_forward(const nn_net_t *net, const int8_t *in, int8_t *out, int8_t *scratch,
                    size_t scratch_bytes);

/* Index of the largest of q[0 .. n−1], the lowest index among equals
 * (a deterministic tie rule: int8 outputs tie more often than floats);
 * 0 for n == 0. */
uint16_t nn_argmax_s8(const int8_t *q, uint16_t n);

/* The input vector of an n-bit packed state: out[i] = bit i of bits ? one : 0
 * (bit 0 first), n ≤ 32. */
void nn_input_from_bits(uint32_t bits, uint16_t n, int8_t one, int8_t *out);

#endif /* SWARMHH_FIRMWARE_NN_NN_NET_H */

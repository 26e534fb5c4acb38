/* The int8 MLP of nn_net.h: layers in turn over two activation buffers. */
#include "nn_net.h"

#include <string.h>

#define NN_STATE_BITS_MAX 32u

uint16_t nn_net_inputs(const nn_net_t *net)
{
    return net->layers == 0u ? 0u : net->layer[0].n_in;
}

uint16_t nn_net_outputs(const nn_net_t *net)
{
    return net->layers == 0u ? 0u : net->layer[net->layers - 1u].n_out;
}

size_t nn_net_scratch_bytes(const nn_net_t *net)
{
    size_t widest = 0;
    for (uint8_t l = 0; l < net->layers; ++l) {
        const size_t w = net->layer[l].n_in > net->layer[l].n_out ? net->layer[l].n_in : net->layer[l].n_out;
        if (w > widest) {
            widest = w;
        }
    }
    return NN_SCRATCH_BYTES(widest);
}

bool nn_net_forward(const nn_net_t *net, const int8_t *in, int8_t *out, int8_t *scratch,
                    size_t scratch_bytes)
{
    if (net == NULL || in == NULL || out == NULL || scratch == NULL || net->layers == 0u ||
        net->layers > NN_LAYERS_MAX || scratch_bytes < nn_net_scratch_bytes(net)) {
        return false;
    }
    const size_t half = scratch_bytes / 2u;
    int8_t *a = scratch;
    int8_t *b = scratch + half;
    /* The input, zero-padded to the first layer's stride (the kernel reads
     * whole words; padding multiplies by zero weights anyway). */
    const nn_dense_t *first = &net->layer[0];
    memcpy(a, in, first->n_in);
    memset(a + first->n_in, 0, (size_t)first->stride - first->n_in);
    for (uint8_t l = 0; l < net->layers; ++l) {
        const nn_dense_t *layer = &net->layer[l];
        nn_dense_s8(layer, a, b);
        /* b holds n_out bytes; the next layer reads its stride of them. */
        memset(b + layer->n_out, 0, NN_STRIDE(layer->n_out) - layer->n_out);
        int8_t *t = a;
        a = b;
        b = t;
    }
    memcpy(out, a, nn_net_outputs(net));
    return true;
}

uint16_t nn_argmax_s8(const int8_t *q, uint16_t n)
{
    uint16_t best = 0;
    for (uint16_t i = 1; i < n; ++i) {
        if (q[i] > q[best]) {
            best = i;
        }
    }
    return best;
}

void nn_input_from_bits(uint32_t bits, uint16_t n, int8_t one, int8_t *out)
{
    for (uint16_t i = 0; i < n && i < NN_STATE_BITS_MAX; ++i) {
        out[i] = ((bits >> i) & 1u) != 0u ? one : (int8_t)0;
    }
}

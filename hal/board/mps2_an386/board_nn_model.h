/* The Cortex-M4 check image's compiled-in model (board_nn_model.c, generated). */
#ifndef SWARMHH_BOARD_MPS2_AN386_BOARD_NN_MODEL_H
#define SWARMHH_BOARD_MPS2_AN386_BOARD_NN_MODEL_H

#include <stdint.h>

#define BOARD_NN_MODEL_BYTES 16348u
#define BOARD_NN_MODEL_WORDS 4087u
#define BOARD_NN_MODEL_INPUTS 13u
#define BOARD_NN_MODEL_OUTPUTS 8u
#define BOARD_NN_MODEL_SHOWN 4u
#define BOARD_NN_MODEL_TARGET "bridging_h,raster_h,circling,neighbourhood,raster_v,flocking,sweeping,exploring"
#define BOARD_NN_MODEL_INPUT_ONE 127 /* s_x = 1/127: a set state bit */
#define BOARD_NN_FNV_OFFSET 2166136261u
#define BOARD_NN_FNV_PRIME 16777619u

/* The blob (nn_blob.h), as little-endian words: 4-byte aligned. */
extern const uint32_t board_nn_model_words[BOARD_NN_MODEL_WORDS];
/* FNV-1a over the reference's int8 outputs of states 0 .. 8191, in order. */
extern const uint32_t board_nn_model_outputs_fnv1a;
extern const int8_t board_nn_model_first_outputs[BOARD_NN_MODEL_SHOWN][BOARD_NN_MODEL_OUTPUTS];

#endif /* SWARMHH_BOARD_MPS2_AN386_BOARD_NN_MODEL_H */

/* The swarm key of the frame fuzzer and its seed writer: v2 seeds are
 * signed with it, and the mutator re-signs mutants with it so the fuzzer
 * gets past the MAC to the payload decoder. */
#ifndef SWARMHH_FUZZ_FRAME_KEY_H
#define SWARMHH_FUZZ_FRAME_KEY_H

#include "swarmhh/proto/frame.h"

static const proto_frame_key_t fuzz_frame_key = { .bytes = { 0xf0, 0xe1, 0xd2, 0xc3, 0xb4, 0xa5, 0x96, 0x87,
                                                             0x78, 0x69, 0x5a, 0x4b, 0x3c, 0x2d, 0x1e, 0x0f } };

#endif /* SWARMHH_FUZZ_FRAME_KEY_H */

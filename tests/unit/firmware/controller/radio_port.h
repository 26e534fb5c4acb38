/* The robot's receive port (ctrl_radio_t.receive) as the controller tests
 * stand it in: the next frame of a fake HAL's hyper-heuristic queue that
 * the codec accepts, as robot.c's receive path hands it over without a
 * swarm key (v1 frames); refused frames are skipped, as the robot skips
 * (and counts) them. */
#ifndef SWARMHH_TESTS_CONTROLLER_RADIO_PORT_H
#define SWARMHH_TESTS_CONTROLLER_RADIO_PORT_H

#include <stdbool.h>

#include "hal_fake.h"
#include "swarmhh/proto/frame.h"

static inline bool radio_port_receive(hal_fake_t *fake, proto_frame_header_t *hdr, proto_msg_t *msg)
{
    uint8_t buf[HAL_RADIO_FRAME_MAX];
    size_t len;
    while ((len = hal_radio_receive(&fake->hal, HAL_RADIO_HH, buf, sizeof buf)) > 0u) {
        if (proto_frame_decode(buf, len, hdr, msg) == PROTO_FRAME_OK) {
            return true;
        }
    }
    return false;
}

/* For an owner whose first member is its hal_fake_t (the tests' fixtures). */
static inline bool radio_port_receive_owner(void *owner, proto_frame_header_t *hdr, proto_msg_t *msg)
{
    return radio_port_receive((hal_fake_t *)owner, hdr, msg);
}

#endif /* SWARMHH_TESTS_CONTROLLER_RADIO_PORT_H */

/* CRC-32 of the radio frame trailer.
 *
 * CRC-32/ISO-HDLC, the "IEEE 802.3" CRC that zlib, PNG and Ethernet use:
 * polynomial 0x04C11DB7 processed reflected (0xEDB88320), initial value
 * 0xFFFFFFFF, input and output reflected, final XOR 0xFFFFFFFF. Check value:
 * proto_crc32("123456789", 9) == 0xCBF43926. The value is a number; the frame
 * codec transmits it big-endian (frame.h). */
#ifndef SWARMHH_PROTO_CRC32_H
#define SWARMHH_PROTO_CRC32_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* CRC-32 of data[0 .. len-1]; data may be NULL when len is 0. */
uint32_t proto_crc32(const uint8_t *data, size_t len);

/* zlib-style continuation: starting from crc = 0,
 * crc = proto_crc32_update(crc, part, n) over consecutive parts gives the
 * CRC of their concatenation. */
uint32_t proto_crc32_update(uint32_t crc, const uint8_t *data, size_t len);

#ifdef __cplusplus
}
#endif

#endif /* SWARMHH_PROTO_CRC32_H */

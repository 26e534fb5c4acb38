/* CRC-32/ISO-HDLC, a nibble at a time from a 16-entry const table (64 bytes
 * of flash instead of the 1 KiB byte-wise table; a 100-byte frame costs 200
 * table steps). */
#include "swarmhh/proto/crc32.h"

/* crc_nibble_table[n] = CRC register after shifting nibble n through the
 * reflected polynomial 0xEDB88320 four times. */
static const uint32_t crc_nibble_table[16] = {
    0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu,
    0x76DC4190u, 0x6B6B51F4u, 0x4DB26158u, 0x5005713Cu,
    0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu,
    0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu,
};

uint32_t proto_crc32_update(uint32_t crc, const uint8_t *data, size_t len)
{
    crc = ~crc; /* initial value 0xFFFFFFFF; undoes the final XOR when chaining */
    for (size_t i = 0; i < len; i++) {
        crc ^= (uint32_t)data[i];
        crc = (crc >> 4) ^ crc_nibble_table[crc & 0x0Fu]; /* low nibble first: reflected */
        crc = (crc >> 4) ^ crc_nibble_table[crc & 0x0Fu];
    }
    return ~crc; /* final XOR 0xFFFFFFFF */
}

uint32_t proto_crc32(const uint8_t *data, size_t len)
{
    return proto_crc32_update(0u, data, len);
}

/* SipHash-2-4, written for size: one round function called in loops
 * (2 compression rounds per 8-byte word, 4 finalisation rounds), the last
 * partial word assembled byte by byte. siphash.h cites the specification. */
#include "swarmhh/proto/siphash.h"

enum {
    SIPHASH_C_ROUNDS = 2, /* the "2" of SipHash-2-4: rounds per message word */
    SIPHASH_D_ROUNDS = 4, /* the "4": finalisation rounds */
};

static uint64_t rotl(uint64_t x, unsigned b) { return (x << b) | (x >> (64u - b)); }

static uint64_t load_le64(const uint8_t *p)
{
    uint64_t v = 0;
    for (unsigned i = 8; i-- > 0;) {
        v = (v << 8) | p[i];
    }
    return v;
}

/* One SipRound on the state v[0..3]. */
static void sip_round(uint64_t v[4])
{
    v[0] += v[1];
    v[1] = rotl(v[1], 13) ^ v[0];
    v[0] = rotl(v[0], 32);
    v[2] += v[3];
    v[3] = rotl(v[3], 16) ^ v[2];
    v[0] += v[3];
    v[3] = rotl(v[3], 21) ^ v[0];
    v[2] += v[1];
    v[1] = rotl(v[1], 17) ^ v[2];
    v[2] = rotl(v[2], 32);
}

static void compress(uint64_t v[4], uint64_t m)
{
    v[3] ^= m;
    for (int r = 0; r < SIPHASH_C_ROUNDS; r++) {
        sip_round(v);
    }
    v[0] ^= m;
}

uint64_t proto_siphash24(const uint8_t key[PROTO_SIPHASH_KEY_SIZE], const uint8_t *data, size_t len)
{
    const uint64_t k0 = load_le64(key);
    const uint64_t k1 = load_le64(key + 8);
    /* The initialisation constants: "somepseudorandomlygeneratedbytes". */
    uint64_t v[4] = {
        k0 ^ 0x736f6d6570736575ull,
        k1 ^ 0x646f72616e646f6dull,
        k0 ^ 0x6c7967656e657261ull,
        k1 ^ 0x7465646279746573ull,
    };
    const size_t whole = len - len % 8u;
    for (size_t i = 0; i < whole; i += 8u) {
        compress(v, load_le64(data + i));
    }
    /* Last word: the remaining 0..7 bytes, little-endian, length mod 256 in the top byte. */
    uint64_t last = (uint64_t)(len & 0xFFu) << 56;
    for (size_t i = whole; i < len; i++) {
        last |= (uint64_t)data[i] << (8u * (i - whole));
    }
    compress(v, last);
    v[2] ^= 0xFFu;
    for (int r = 0; r < SIPHASH_D_ROUNDS; r++) {
        sip_round(v);
    }
    return v[0] ^ v[1] ^ v[2] ^ v[3];
}

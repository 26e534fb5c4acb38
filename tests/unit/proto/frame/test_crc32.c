/* Tests for proto/frame/crc32.c: CRC-32/ISO-HDLC against published check
 * values, chaining, and single-bit error detection. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdint.h>
#include <string.h>

#include "swarmhh/proto/crc32.h"

static uint32_t crc_of(const char *s) { return proto_crc32((const uint8_t *)s, strlen(s)); }

static void test_crc32_of_check_string_is_cbf43926(void **state)
{
    (void)state;
    assert_int_equal(crc_of("123456789"), 0xCBF43926u); /* the catalogue's check value */
}

static void test_crc32_matches_published_vectors(void **state)
{
    (void)state;
    assert_int_equal(proto_crc32(NULL, 0), 0x00000000u);
    assert_int_equal(crc_of("a"), 0xE8B7BE43u);
    assert_int_equal(crc_of("abc"), 0x352441C2u);
    assert_int_equal(crc_of("The quick brown fox jumps over the lazy dog"), 0x414FA339u);

    uint8_t block[32];
    memset(block, 0x00, sizeof block);
    assert_int_equal(proto_crc32(block, sizeof block), 0x190A55ADu);
    memset(block, 0xFF, sizeof block);
    assert_int_equal(proto_crc32(block, sizeof block), 0xFF6CAB0Bu);
}

static void test_crc32_update_over_parts_equals_one_pass(void **state)
{
    (void)state;
    const uint8_t *msg = (const uint8_t *)"123456789";
    for (size_t split = 0; split <= 9; split++) {
        uint32_t crc = proto_crc32_update(0u, msg, split);
        crc = proto_crc32_update(crc, msg + split, 9 - split);
        assert_int_equal(crc, 0xCBF43926u);
    }
}

static void test_crc32_changes_on_every_single_bit_flip(void **state)
{
    (void)state;
    uint8_t data[64];
    for (size_t i = 0; i < sizeof data; i++) {
        data[i] = (uint8_t)(i * 37u + 11u);
    }
    const uint32_t good = proto_crc32(data, sizeof data);
    for (size_t bit = 0; bit < 8u * sizeof data; bit++) {
        data[bit / 8u] ^= (uint8_t)(1u << (bit % 8u));
        assert_int_not_equal(proto_crc32(data, sizeof data), good);
        data[bit / 8u] ^= (uint8_t)(1u << (bit % 8u));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc32_of_check_string_is_cbf43926),
        cmocka_unit_test(test_crc32_matches_published_vectors),
        cmocka_unit_test(test_crc32_update_over_parts_equals_one_pass),
        cmocka_unit_test(test_crc32_changes_on_every_single_bit_flip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

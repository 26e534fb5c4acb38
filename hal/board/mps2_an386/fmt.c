/* Integer and scaled-float formatting into a bounded line buffer. */
#include "fmt.h"

#include <math.h>

#define FMT_DECIMAL_DIGITS_MAX 10u /* 4294967295 */
#define FMT_INT32_LIMIT_F 2147483520.0f /* largest float below 2^31 */

void fmt_init(fmt_line_t *line)
{
    line->len = 0u;
    line->truncated = false;
    line->text[0] = '\0';
}

void fmt_char(fmt_line_t *line, char c)
{
    if (line->len < FMT_LINE_MAX) {
        line->text[line->len++] = c;
    } else {
        line->truncated = true;
    }
}

void fmt_str(fmt_line_t *line, const char *s)
{
    while (*s != '\0') {
        fmt_char(line, *s++);
    }
}

void fmt_u32(fmt_line_t *line, uint32_t value)
{
    char digits[FMT_DECIMAL_DIGITS_MAX];
    size_t n = 0u;
    do {
        digits[n++] = (char)('0' + (char)(value % 10u));
        value /= 10u;
    } while (value != 0u);
    while (n > 0u) {
        fmt_char(line, digits[--n]);
    }
}

void fmt_i32(fmt_line_t *line, int32_t value)
{
    if (value < 0) {
        fmt_char(line, '-');
        /* Negate in unsigned arithmetic so INT32_MIN is exact. */
        fmt_u32(line, 0u - (uint32_t)value);
    } else {
        fmt_u32(line, (uint32_t)value);
    }
}

void fmt_hex32(fmt_line_t *line, uint32_t value)
{
    static const char hex[] = "0123456789abcdef";
    fmt_str(line, "0x");
    for (int shift = 28; shift >= 0; shift -= 4) {
        fmt_char(line, hex[(value >> (unsigned)shift) & 0xfu]);
    }
}

void fmt_scaled(fmt_line_t *line, float value, float scale)
{
    if (isnan(value)) {
        fmt_str(line, "nan");
        return;
    }
    if (isinf(value)) {
        fmt_str(line, value > 0.0f ? "inf" : "-inf");
        return;
    }
    float scaled = value * scale;
    scaled += (scaled >= 0.0f) ? 0.5f : -0.5f;
    if (scaled >= FMT_INT32_LIMIT_F) {
        fmt_i32(line, INT32_MAX);
    } else if (scaled <= -FMT_INT32_LIMIT_F) {
        fmt_i32(line, INT32_MIN);
    } else {
        fmt_i32(line, (int32_t)scaled); /* truncation toward zero completes the rounding */
    }
}

void fmt_decimal(fmt_line_t *line, float value, unsigned decimals)
{
    if (!isfinite(value)) {
        fmt_scaled(line, value, 1.0f);
        return;
    }
    if (decimals > FMT_DECIMALS_MAX) {
        decimals = FMT_DECIMALS_MAX;
    }
    uint32_t unit = 1u; /* 10^decimals */
    for (unsigned i = 0u; i < decimals; ++i) {
        unit *= 10u;
    }
    float scaled = fabsf(value) * (float)unit + 0.5f;
    if (scaled >= FMT_INT32_LIMIT_F) {
        scaled = FMT_INT32_LIMIT_F;
    }
    const uint32_t n = (uint32_t)scaled; /* truncation completes the rounding */
    if (value < 0.0f && n != 0u) {
        fmt_char(line, '-');
    }
    fmt_u32(line, n / unit);
    if (decimals == 0u) {
        return;
    }
    fmt_char(line, '.');
    for (uint32_t digit = unit / 10u; digit > 0u; digit /= 10u) {
        fmt_char(line, (char)('0' + (char)((n / digit) % 10u)));
    }
}

const char *fmt_cstr(fmt_line_t *line)
{
    if (line->truncated && line->len > 0u) {
        line->text[line->len - 1u] = '~';
    }
    line->text[line->len] = '\0';
    return line->text;
}

/* A tiny line formatter for the board's console: strings, integers, hex
 * and floats printed as scaled integers (e.g. rad/s as mrad/s). It stands
 * in for printf, which would pull newlib's stdio and with it malloc. */
#ifndef SWARMHH_BOARD_MPS2_AN386_FMT_H
#define SWARMHH_BOARD_MPS2_AN386_FMT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define FMT_LINE_MAX 160u /* characters in one line, NUL excluded */

/* One line being built. Appends past FMT_LINE_MAX are dropped and the
 * line is marked truncated (it then ends in "~"), never overrun. */
typedef struct fmt_line {
    char text[FMT_LINE_MAX + 1u];
    size_t len;
    bool truncated;
} fmt_line_t;

void fmt_init(fmt_line_t *line);
void fmt_char(fmt_line_t *line, char c);
void fmt_str(fmt_line_t *line, const char *s);
void fmt_u32(fmt_line_t *line, uint32_t value);
void fmt_i32(fmt_line_t *line, int32_t value);
/* "0x" and exactly 8 hex digits. */
void fmt_hex32(fmt_line_t *line, uint32_t value);
/* value × scale rounded half away from zero, as a decimal integer:
 * fmt_scaled(l, 1.2345f, 1000.0f) appends "1235". Writes "nan", "inf" or
 * "-inf" for non-finite values and saturates at the int32 range. */
void fmt_scaled(fmt_line_t *line, float value, float scale);
/* value with `decimals` (0..FMT_DECIMALS_MAX) digits after the point,
 * rounded half away from zero: fmt_decimal(l, -0.0415f, 3) appends
 * "-0.042". Non-finite values as fmt_scaled; |value| · 10^decimals
 * saturates at the int32 range. */
#define FMT_DECIMALS_MAX 6u
void fmt_decimal(fmt_line_t *line, float value, unsigned decimals);

/* The NUL-terminated text. */
const char *fmt_cstr(fmt_line_t *line);

#endif /* SWARMHH_BOARD_MPS2_AN386_FMT_H */

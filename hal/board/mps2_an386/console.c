/* Console lines over semihosting. */
#include "console.h"

#include "semihost.h"

void console_line(fmt_line_t *line)
{
    semihost_write0(fmt_cstr(line));
    semihost_writec('\n');
}

void console_str(const char *text)
{
    semihost_write0(text);
    semihost_writec('\n');
}

/* An image that calls malloc, linked without the post-build heap check so
 * a test can run that check on it and prove it names the allocator. */
#include <stdint.h>
#include <stdlib.h>

#include "console.h"

int main(void)
{
    volatile uint8_t *p = malloc(16u);
    if (p == NULL) {
        return 1;
    }
    p[0] = 1u;
    console_str("probe: malloc returned memory");
    free((void *)(uintptr_t)p);
    return 0;
}

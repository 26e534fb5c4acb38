/* A deliberate mutable static (in .bss and .data), the thing DESIGN.md
 * invariant 3 forbids: check_no_mutable_statics.cmake must reject this
 * library, or that check proves nothing. Never linked into anything. */
int swarmhh_canary_bump(void);

static int canary_counter;     /* .bss */
static int canary_total = 42;  /* .data */

int swarmhh_canary_bump(void)
{
    canary_total += ++canary_counter;
    return canary_total;
}

/* H2 Exploring, Alg. 6 of §4.3.3.
 *
 * Line 5 adds randomNoise(−0.1, 1) to ω on every tick the total dirt is
 * below T_dirt, so over clean surface the robot curls away (the range is
 * biased to the left, as written) until it sees dirt, when line 7 sets
 * ω = 0 and it runs straight. The accumulated ω is held within ±Ω_max so
 * it cannot wind up beyond what the motors can turn. */
#include "behaviours/exploring.h"

#include "util/fw_math.h"
#include "util/fw_random.h"

exploring_config_t exploring_default_config(void)
{
    exploring_config_t cfg = {
        /* The thesis gives neither v_exp nor T_dirt (both irace-tuned, §4.5).
         * v_exp = V_max (Table 3.1) cleans fastest. A pass removes 14.9 % of
         * the dirt (§3.2.1), so once-cleaned surface reads 0.851 per camera;
         * T_dirt = 3.6 of 4 flags surface that is mostly cleaned already. */
        .v_exp_mps = 0.5f,
        .t_dirt = 3.6f,
        .noise_lo_radps = -0.1f, /* Alg. 6 line 5 */
        .noise_hi_radps = 1.0f,  /* Alg. 6 line 5 */
    };
    return cfg;
}

void exploring_enter(exploring_state_t *st) { st->omega_radps = 0.0f; }

body_twist_t exploring_step(exploring_state_t *st, const exploring_config_t *cfg,
                            const diff_drive_config_t *drive, const hal_t *hal, const sense_t *s)
{
    if (sense_total_dirt(s) < cfg->t_dirt) { /* line 4 */
        const float noise = fw_random_range(hal, cfg->noise_lo_radps, cfg->noise_hi_radps);
        st->omega_radps = fw_clampf(st->omega_radps + noise, -drive->omega_max_radps,
                                    drive->omega_max_radps); /* line 5 */
    } else {
        st->omega_radps = 0.0f; /* line 7 */
    }
    const body_twist_t cmd = { .v_mps = cfg->v_exp_mps, .omega_radps = st->omega_radps }; /* line 2 */
    return cmd;
}

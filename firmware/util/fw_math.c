/* Angle wrapping for headings and bearings. */
#include "util/fw_math.h"

#include <math.h>

float fw_wrap_angle(float a_rad)
{
    if (!(a_rad > -FW_PI && a_rad <= FW_PI)) {
        /* fmodf keeps huge inputs cheap; the two corrections land (-π, π]. */
        a_rad = fmodf(a_rad, FW_TWO_PI);
        if (a_rad <= -FW_PI) {
            a_rad += FW_TWO_PI;
        } else if (a_rad > FW_PI) {
            a_rad -= FW_TWO_PI;
        }
    }
    return a_rad;
}

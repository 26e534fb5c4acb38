// The dirt density grid and the §3.2.1 cleaning model.
#include "env/dirt_field.hpp"

#include <algorithm>
#include <cmath>

namespace swarmhh::sim {

DirtField::DirtField(const Layout &layout, float cell_m, DirtPattern pattern, int patches,
                     float patch_radius_m, Rng &rng)
    : nx_(std::max(1, static_cast<int>(std::ceil(layout.width_m / cell_m)))),
      ny_(std::max(1, static_cast<int>(std::ceil(layout.height_m / cell_m)))),
      cell_(cell_m),
      inv_cell_(1.0f / cell_m),
      tiles_x_(static_cast<size_t>((nx_ + kTileMask) >> kTileShift)),
      d_(tiles_x_ * static_cast<size_t>((ny_ + kTileMask) >> kTileShift) << (2 * kTileShift), 0.0f)
{
    std::vector<Vec2> centres;
    if (pattern == DirtPattern::kPatchy) {
        for (int i = 0; i < patches; ++i) {
            centres.push_back({static_cast<float>(rng.uniform(0.0, layout.width_m)),
                               static_cast<float>(rng.uniform(0.0, layout.height_m))});
        }
    }
    const float r2 = patch_radius_m * patch_radius_m;
    for (int iy = 0; iy < ny_; ++iy) {
        for (int ix = 0; ix < nx_; ++ix) {
            const Vec2 c{(static_cast<float>(ix) + 0.5f) * cell_, (static_cast<float>(iy) + 0.5f) * cell_};
            float v = 0.0f;
            if (!layout.over_gap(c)) {
                if (pattern == DirtPattern::kUniform) {
                    v = 1.0f;
                } else {
                    for (const Vec2 &p : centres) {
                        if (length_sq(c - p) <= r2) { v = 1.0f; break; }
                    }
                }
            }
            d_[at(ix, iy)] = v;
        }
    }
    hide_under(layout, false);  // the first pillars stand on no dirt: nothing to give back
    initial_m2_ = remaining_m2();
}

void DirtField::cover(const Layout &layout)
{
    for (const Covered &c : covered_) d_[c.index] += c.hidden;  // the old pillars' dirt comes back
    covered_.clear();
    hide_under(layout, true);
}

void DirtField::hide_under(const Layout &layout, bool keep)
{
    covered_cells_ = 0;
    const float r = layout.obstacle_radius_m;
    const float r2 = r * r;
    for (const Vec2 &o : layout.obstacles) {
        // Cells whose centre (i + 0.5) · cell lies within r of o.
        const int ix0 = std::max(0, static_cast<int>(std::floor((o.x - r) * inv_cell_ - 0.5f)));
        const int ix1 = std::min(nx_ - 1, static_cast<int>(std::ceil((o.x + r) * inv_cell_ - 0.5f)));
        const int iy0 = std::max(0, static_cast<int>(std::floor((o.y - r) * inv_cell_ - 0.5f)));
        const int iy1 = std::min(ny_ - 1, static_cast<int>(std::ceil((o.y + r) * inv_cell_ - 0.5f)));
        for (int iy = iy0; iy <= iy1; ++iy) {
            for (int ix = ix0; ix <= ix1; ++ix) {
                const Vec2 c{(static_cast<float>(ix) + 0.5f) * cell_, (static_cast<float>(iy) + 0.5f) * cell_};
                if (length_sq(c - o) >= r2) continue;
                const size_t index = at(ix, iy);
                float &cell = d_[index];
                covered_cells_++;
                // Only hidden dirt is kept to give back (giving back 0 would
                // change nothing): so a cell under two pillars, or a clean
                // one, is listed at most once, and the first pillars (whose
                // cells start clean) list none: at scale, millions of zeros
                // the field no longer holds.
                if (keep && cell != 0.0f) covered_.push_back({index, cell});
                cell = 0.0f;
            }
        }
    }
}

double DirtField::hidden_m2() const
{
    double sum = 0.0;
    for (const Covered &c : covered_) sum += c.hidden;
    return sum * static_cast<double>(cell_) * static_cast<double>(cell_);
}

double DirtField::remaining_m2() const
{
    double sum = 0.0;
    for (int iy = 0; iy < ny_; ++iy) {  // the field's order, so the sum is the same to the bit
        for (int ix = 0; ix < nx_; ++ix) sum += d_[at(ix, iy)];
    }
    return sum * static_cast<double>(cell_) * static_cast<double>(cell_);
}

double DirtField::clean_segment(Pose from, Vec2 to, float dt_s, const CleaningParams &params)
{
    const Vec2 delta = to - from.p;
    const float dist = length(delta);
    if (dist < 1e-6f || dt_s <= 0.0f) return 0.0;
    const float v = dist / dt_s;
    const float fraction =
        1.0f - std::pow(1.0f - params.pass_fraction, std::min(params.v_max_mps / v, 1.0e3f));
    // The head lies across the direction of travel; the swept region is the
    // rectangle [0, dist) along `along` × [−w/2, w/2] across it, half-open
    // so consecutive ticks tile a straight run with no cell cleaned twice.
    const Vec2 along = (1.0f / dist) * delta;
    const Vec2 side{-along.y, along.x};
    const float half_w = 0.5f * params.head_width_m();
    const Vec2 corners[4] = {from.p + half_w * side, from.p - half_w * side, to + half_w * side, to - half_w * side};
    float minx = corners[0].x, maxx = corners[0].x, miny = corners[0].y, maxy = corners[0].y;
    for (const Vec2 &c : corners) {
        minx = std::min(minx, c.x); maxx = std::max(maxx, c.x);
        miny = std::min(miny, c.y); maxy = std::max(maxy, c.y);
    }
    const int iy0 = std::max(0, static_cast<int>(std::floor(miny / cell_)));
    const int iy1 = std::min(ny_ - 1, static_cast<int>(std::floor(maxy / cell_)));
    double removed = 0.0;
    for (int iy = iy0; iy <= iy1; ++iy) {
        // On this row's centre line, the swept rectangle is an x-interval:
        // clip x against 0 <= along < dist and |across| <= w/2.
        const float cy = (static_cast<float>(iy) + 0.5f) * cell_;
        float xl = minx, xr = maxx;
        auto clip = [&](float gx, float g0, float lo, float hi) {
            // constraint lo <= g0 + gx·(x − from.x) <= hi
            if (std::fabs(gx) < 1e-9f) {
                if (g0 < lo || g0 > hi) xr = xl - 1.0f;  // row misses
                return;
            }
            float a = from.p.x + (lo - g0) / gx, b = from.p.x + (hi - g0) / gx;
            if (a > b) std::swap(a, b);
            xl = std::max(xl, a);
            xr = std::min(xr, b);
        };
        clip(along.x, (cy - from.p.y) * along.y, 0.0f, dist);
        clip(side.x, (cy - from.p.y) * side.y, -half_w, half_w);
        if (xr < xl) continue;
        const int ix0 = std::max(0, static_cast<int>(std::floor(xl / cell_)));
        const int ix1 = std::min(nx_ - 1, static_cast<int>(std::floor(xr / cell_)));
        for (int ix = ix0; ix <= ix1; ++ix) {
            const Vec2 c{(static_cast<float>(ix) + 0.5f) * cell_, cy};
            const Vec2 rel = c - from.p;
            const float a = dot(rel, along);
            if (a < 0.0f || a >= dist) continue;  // exact test on the cell centre
            if (std::fabs(dot(rel, side)) > half_w) continue;
            float &cell = d_[at(ix, iy)];
            const float take = cell * fraction;
            cell -= take;
            removed += take;
        }
    }
    return removed * static_cast<double>(cell_) * static_cast<double>(cell_);
}

ConePattern::ConePattern(float half_rad, float radius_m)
{
    // 3 rings × 4 rays; ring k at radius (k + 0.5)/3 · R weighs by its radius
    // so each sample stands for an equal-ish share of the sector's area.
    for (int k = 0; k < kRings; ++k) {
        const float r = (static_cast<float>(k) + 0.5f) / kRings * radius_m;
        for (int j = 0; j < kRays; ++j) {
            const float a = -half_rad + (static_cast<float>(j) + 0.5f) / kRays * 2.0f * half_rad;
            offsets_[k * kRays + j] = r * unit_from_angle(a);
            weights_[k * kRays + j] = r;
            weight_sum_ += r;
        }
    }
}

float ConePattern::mean(const DirtField &field, Vec2 centre, Vec2 axis) const
{
    float sum = 0.0f;
    for (int i = 0; i < kSamples; ++i) {
        const Vec2 o = offsets_[i];
        const Vec2 world{axis.x * o.x - axis.y * o.y, axis.y * o.x + axis.x * o.y};
        sum += weights_[i] * field.density_at(centre + world);
    }
    return weight_sum_ > 0.0f ? sum / weight_sum_ : 0.0f;
}

}  // namespace swarmhh::sim

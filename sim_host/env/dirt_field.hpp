// The dirt on the surfaces: a density grid in [0, 1] (1 = untouched), zero
// over gaps and under pillars, and the cleaning model of §3.2.1.
//
// Pillars. A cell whose centre lies inside a pillar (distance to its centre
// < the pillar's radius) holds no dirt: nothing there can be reached, seen
// by a dirt camera or cleaned, and "dirt at start" (initial_m2) counts only
// the surface robots can reach. Cells under the pillars a field is built
// with start clean (they are not dirty surface). When pillars move
// (dynamic obstacles, cover()), the dirt under a pillar's new place is
// hidden, not destroyed: it is kept aside, reads as 0 and counts in neither
// remaining_m2() nor what robots clean, and it comes back as it was when the
// pillar moves off; the cells the first pillars stood on come out clean.
// So the dirt on the surface (visible + hidden) only ever falls by
// cleaning, and initial_m2 bounds what a run can clean. Deleting the dirt
// under a moved pillar instead would drain the surface by itself: 50
// pillars cover 70.5 m², about a fifth of the reachable surface, per move.
//
// Cleaning model. §3.2.1 gives two figures: a robot collects 14.9 % of the
// available dirt per pass at V_max = 0.5 m/s, and cleans at most
// 0.0745 m²/s. Counting cleaned area as dirt removed × area, a head of width
// w passing at V_max cleans V_max · w · 0.149 m²/s, so both figures hold
// together only with w = 0.0745 / (0.5 · 0.149) = 1.0 m. The head is
// therefore 1.0 m wide (wider than the 0.6 m body: the wipers and brushes,
// and the dirt cameras reach 0.6 m from the centre). A slower pass dwells
// longer and removes more: fraction(v) = 1 − (1 − 0.149)^(V_max / v), so the
// rate v · w · fraction(v) is largest at V_max, as the thesis states.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geom.hpp"
#include "core/huge_pages.hpp"
#include "core/rng.hpp"
#include "env/layout.hpp"
#include "swarmhh/hal/robot_facts.h"

namespace swarmhh::sim {

struct CleaningParams {
    float pass_fraction = HAL_CLEAN_PASS_FRACTION;  // §3.2.1: collected per pass at V_max
    float v_max_mps = HAL_V_MAX_MPS;                // Table 3.1
    float max_rate_m2ps = HAL_CLEAN_RATE_MAX_M2PS;  // Table 3.1: maximum cleaning speed
    // Head width [m] that makes both figures hold (see above).
    float head_width_m() const { return max_rate_m2ps / (v_max_mps * pass_fraction); }
};

class DirtField {
public:
    DirtField() = default;
    // Fill the field for `layout`: uniform 1.0, or patchy (random discs of
    // dirt on clean surface); gap cells and cells under layout.obstacles
    // hold nothing (see above).
    DirtField(const Layout &layout, float cell_m, DirtPattern pattern, int patches,
              float patch_radius_m, Rng &rng);

    // The pillars now stand at layout.obstacles (radius
    // layout.obstacle_radius_m): give back the dirt the previous ones hid,
    // then hide the dirt under the new ones (see above).
    void cover(const Layout &layout);
    // Dirt hidden under pillars that moved onto it [m²-equivalent].
    double hidden_m2() const;
    // Cells whose centre lies under a pillar now.
    size_t covered_cells() const { return covered_cells_; }
    // Bytes the field holds: the grid and the dirt hidden under pillars
    // (the bench's memory split).
    size_t memory_bytes() const { return d_.size() * sizeof(float) + covered_.capacity() * sizeof(Covered); }

    int nx() const { return nx_; }
    int ny() const { return ny_; }
    float cell_m() const { return cell_; }
    float density_at(Vec2 p) const
    {
        // Truncation equals floor here: negatives are rejected first.
        if (p.x < 0.0f || p.y < 0.0f) return 0.0f;
        const int ix = static_cast<int>(p.x * inv_cell_), iy = static_cast<int>(p.y * inv_cell_);
        if (ix >= nx_ || iy >= ny_) return 0.0f;
        return density(ix, iy);
    }
    float density(int ix, int iy) const { return d_[at(ix, iy)]; }
    // Total dirt [m²-equivalent] still on the reachable surface (not under a
    // pillar, not over a gap), and on it at the start.
    double remaining_m2() const;
    double initial_m2() const { return initial_m2_; }

    // Clean under a head of width `head_m` centred on the robot moving from
    // `from` to `to` in `dt_s`: each cell whose centre the head sweeps loses
    // fraction(v) of its dirt, once. Returns the dirt removed [m²].
    double clean_segment(Pose from, Vec2 to, float dt_s, const CleaningParams &params);

private:
    // Zero the cells under layout.obstacles; with `keep`, list the dirt
    // hidden there for cover() to give back.
    void hide_under(const Layout &layout, bool keep);
    // Storage: 4 × 4-cell tiles of one 64-byte cache line each, the tiles
    // row-major and the cells row-major inside a tile. A dirt camera reads
    // a disc 20 cells across and the cleaning head sweeps a strip 20 cells
    // long each tick; row-major rows put each of those cells on its own
    // line, tiles put four rows of four on one, so a tick misses the cache
    // a quarter as often. Every loop still visits the cells in the order of
    // the field (iy, then ix), so sums come out the same to the bit.
    static constexpr int kTileShift = 2;              // 4 cells
    static constexpr int kTileMask = (1 << kTileShift) - 1;
    size_t at(int ix, int iy) const
    {
        const size_t tile = static_cast<size_t>(iy >> kTileShift) * tiles_x_ + static_cast<size_t>(ix >> kTileShift);
        return (tile << (2 * kTileShift)) + static_cast<size_t>(((iy & kTileMask) << kTileShift) | (ix & kTileMask));
    }
    int nx_ = 0, ny_ = 0;
    float cell_ = 0.05f;
    float inv_cell_ = 20.0f;
    size_t tiles_x_ = 0;  // tiles per row of tiles
    std::vector<float, HugePageAllocator<float>> d_;  // at(ix, iy); padding cells hold 0
    double initial_m2_ = 0.0;
    // Cells under a pillar that hide dirt: index into d_ and the dirt hidden there.
    struct Covered {
        size_t index;
        float hidden;
    };
    std::vector<Covered> covered_;
    size_t covered_cells_ = 0;  // cells whose centre lies under a pillar, hiding dirt or not
};

// A dirt camera's view: the mean density over a cone sector with its apex
// at the robot centre, half-angle `half_rad` and radius `radius_m`, sampled
// on a fixed polar pattern (deterministic, area-weighted), computed once.
class ConePattern {
public:
    ConePattern(float half_rad, float radius_m);
    // Mean density with the cone's axis along the unit vector `axis`.
    float mean(const DirtField &field, Vec2 centre, Vec2 axis) const;

private:
    static constexpr int kRings = 3, kRays = 4, kSamples = kRings * kRays;
    Vec2 offsets_[kSamples];
    float weights_[kSamples];
    float weight_sum_ = 0.0f;
};

}  // namespace swarmhh::sim

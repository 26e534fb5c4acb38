// Test fixture writer for the policy tool and the Python reader: a learnt
// policy as a run would leave it, and what the tests should find in it.
//   write_example_policy DIR
// writes DIR/robot_0.qpol (8 heuristics, Table 7.2's set, state encoding
// "table5.1", 1000 iterations of the learner on a made-up problem),
// DIR/robot_1.qpol (the same, cut short) and DIR/facts.txt (one
// "key value..." per line: header fields, counts, and sample Q values as
// the hex bit patterns of their f32).
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "output/format.hpp"
#include "output/policy_file.hpp"

namespace out = swarmhh::sim::output;

namespace {

constexpr unsigned kHeuristics = 8;
constexpr unsigned kIterations = 1000;
constexpr const char *kTable72 = "bridging_h,raster_h,circling,neighbourhood,raster_v,flocking,sweeping,exploring";

std::uint32_t xorshift32(std::uint32_t &s)
{
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return s;
}

std::uint32_t bits(float f)
{
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
        return 2;
    }
    const std::string dir = argv[1];
    std::vector<float> q(HH_QTABLE_VALUES(kHeuristics));
    std::vector<std::uint16_t> visits(HH_QTABLE_STATES);
    const hh_qtable_config_t c = hh_qtable_default_config();
    hh_qtable_t t;
    if (!hh_qtable_init(&t, &c, kHeuristics, q.data(), q.size(), visits.data(), visits.size())) return 1;
    // A made-up problem: 64 of the 8192 states, heuristic h in state s pays
    // about (s + h) mod 8 / 8.
    std::uint32_t rng = 2024;
    std::uint16_t s = 0;
    for (unsigned i = 0; i < kIterations; ++i) {
        const std::uint8_t h = hh_qtable_select(&t, s, xorshift32(rng));
        const float r = static_cast<float>((s + h) % 8u) / 8.0f + static_cast<float>(xorshift32(rng) % 100u) / 1000.0f;
        const auto next = static_cast<std::uint16_t>((xorshift32(rng) % 64u) * 128u);
        if (!hh_qtable_update(&t, s, h, r, next)) return 1;
        s = next;
    }
    out::PolicyExpectation id;
    id.encoding_id = "table5.1";
    id.heuristic_set = kTable72;
    id.heuristics = kHeuristics;
    const std::vector<std::uint8_t> blob = out::policy_blob(t, id);
    out::write_policy_file(out::policy_file_path(dir, 0), blob);
    {
        // Cut short as a crash mid-copy would leave it (the writer never does).
        std::ofstream cut(out::policy_file_path(dir, 1), std::ios::binary | std::ios::trunc);
        cut.write(reinterpret_cast<const char *>(blob.data()), static_cast<std::streamsize>(blob.size() / 3));
        if (!cut) return 1;
    }

    std::size_t visited = 0;
    unsigned long visit_sum = 0;
    for (std::uint16_t v : visits) {
        visited += v > 0 ? 1 : 0;
        visit_sum += v;
    }
    std::FILE *f = std::fopen((dir + "/facts.txt").c_str(), "w");
    if (f == nullptr) return 1;
    std::fprintf(f, "encoding table5.1\nstate_bits 13\nk %u\nset %s\n", kHeuristics, kTable72);
    std::fprintf(f, "alpha %08" PRIx32 "\ngamma %08" PRIx32 "\n", bits(c.alpha), bits(c.gamma));
    std::fprintf(f, "epsilon %08" PRIx32 "\nepsilon_text %s\n", bits(hh_qtable_epsilon(&t)),
                 out::fmt_float(hh_qtable_epsilon(&t)).c_str());
    std::fprintf(f, "iterations %u\nstates_visited %zu\nvisit_sum %lu\nbytes %zu\n", hh_qtable_iterations(&t), visited,
                 visit_sum, blob.size());
    const unsigned samples[][2] = {{0, 0}, {0, 7}, {128, 3}, {8064, 5}, {8191, 7}};
    for (const auto &sh : samples) {
        const float v = hh_qtable_q(&t, static_cast<std::uint16_t>(sh[0]), static_cast<std::uint8_t>(sh[1]));
        std::fprintf(f, "q %u %u %08" PRIx32 "\n", sh[0], sh[1], bits(v));
    }
    return std::fclose(f) == 0 ? 0 : 1;
}

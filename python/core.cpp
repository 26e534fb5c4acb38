// swarmhh._core: the simulator as a Python library (pybind11). A thin layer
// over sim::Simulation for python/swarmhh/env.py: it builds a run from the
// same SimConfig the CLI does, hands each robot's host choice to the
// simulated HAL (hal.h's host_choice, read by the firmware's `host`
// controller), ticks to the end of each 1 s iteration, and gives back what
// the firmware reported of it in its q_iteration telemetry (Table 5.1's
// state, Eq. 5.3's reward): the simulator learns a robot's mind only from
// its telemetry (DESIGN.md invariant 8), and so does Python.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "output/format.hpp"
#include "output/map_picture.hpp"
#include "sim/simulation.hpp"

extern "C" {
#include "behaviours/action.h"
#include "behaviours/heuristic.h"
#include "swarmhh/proto/payload.h"
}

namespace py = pybind11;
using namespace swarmhh::sim;
namespace out = swarmhh::sim::output;

namespace {

// What a robot's firmware reported of its last iteration (q_iteration_t).
struct Iteration {
    int64_t count = 0;       // iterations reported so far
    int state = 0;           // s
    int next_state = 0;      // s': Table 5.1's 13 bits now
    int ran = -1;            // what ran as the telemetry names it (a repository id, or an action bin)
    float reward = 0.0f;     // r_u, Eq. 5.3 (percent units)
    double time_s = 0.0;
};

class IterationLog final : public RunObserver {
public:
    explicit IterationLog(int robots) : last(static_cast<size_t>(robots)) {}
    void on_telemetry(const Simulation &, int robot, uint8_t type_id, const uint8_t *payload, size_t len) override
    {
        if (robot < 0 || type_id != PROTO_TYPE_Q_ITERATION) return;
        proto_msg_t m;
        if (proto_payload_decode(PROTO_TYPE_Q_ITERATION, payload, len, &m) != PROTO_FRAME_OK) return;
        Iteration &it = last[static_cast<size_t>(robot)];
        it.count++;
        it.state = static_cast<uint16_t>(m.q_iteration.state);
        it.next_state = static_cast<uint16_t>(m.q_iteration.next_state);
        it.ran = m.q_iteration.heuristic;
        it.reward = m.q_iteration.reward_local;
        it.time_s = static_cast<double>(m.q_iteration.time_ms) * 1e-3;
    }
    std::vector<Iteration> last;
};

Scenario load_scenario(const std::string &arg)
{
    const bool is_file = arg.find('/') != std::string::npos || arg.find('.') != std::string::npos;
    return is_file ? scenario_from_file(arg) : scenario_preset(arg);
}

class Run {
public:
    Run(const std::string &scenario, int robots, const std::string &controller, uint64_t seed, double seconds,
        bool noise, bool gap_avoidance, double interval_s)
    {
        cfg_.scenario = load_scenario(scenario);
        cfg_.robots = robots;
        cfg_.controller = controller;
        cfg_.seed = seed;
        // One tick more than `seconds`: the firmware reports the iteration that
        // ends at `seconds` in the tick after it (its interval end is read at
        // the start of a tick), so the last step gets a fresh report.
        cfg_.seconds = seconds + 1.0 / cfg_.control_hz;
        horizon_s_ = seconds;
        cfg_.noise.enabled = noise;
        cfg_.gap_avoidance = gap_avoidance;  // firmware Alg. 5 (the CLI's --no-gap-avoidance turns it off)
        cfg_.interval_s = interval_s;        // one step [s]; 0: the controller's (1 s), as the CLI's --interval
        if (const std::vector<std::string> p = sim_config_problems(cfg_); !p.empty()) {
            std::string all;
            for (const std::string &s : p) all += (all.empty() ? "" : "; ") + s;
            throw std::invalid_argument(all);
        }
        sim_ = std::make_unique<Simulation>(cfg_);
        log_ = std::make_unique<IterationLog>(robots);
        sim_->add_observer(log_.get());
        interval_ticks_ = static_cast<uint64_t>(std::llround(sim_interval_s(cfg_) * cfg_.control_hz));
        robot_config_t rc;
        std::string why;
        if (firmware_config(cfg_, rc, why) && rc.controller == ROBOT_CTRL_HOST_ACTIONS) {
            for (uint8_t k = 0; k < ACTION_COUNT; ++k) choices_.push_back(action_name(k));
        } else if (firmware_config(cfg_, rc, why)) {
            for (uint8_t k = 0; k < rc.set.count; ++k) {
                choices_.push_back(bhv_name(rc.set.ids[k]));
                set_ids_.push_back(static_cast<int>(rc.set.ids[k]));
            }
        }
    }

    // Tick until every robot still running firmware has reported one more
    // iteration than now, or the run's end; at most two intervals. Returns
    // the ticks run.
    uint64_t advance()
    {
        std::vector<int64_t> before;
        for (const Iteration &it : log_->last) before.push_back(it.count);
        uint64_t n = 0;
        const uint64_t cap = 2 * interval_ticks_;
        while (n < cap && sim_->ticks() < sim_->total_ticks()) {
            sim_->tick();
            ++n;
            bool all = true;
            for (int i = 0; i < sim_->robot_count() && all; ++i) {
                if (running(i)) all = log_->last[static_cast<size_t>(i)].count > before[static_cast<size_t>(i)];
            }
            if (all) break;
        }
        return n;
    }

    bool running(int i) const
    {
        const SimRobot &r = sim_->robot(i);
        return r.alive() && !r.failed() && !r.fallen() && !r.removed() && r.firmware() != nullptr;
    }

    void check(int i) const
    {
        if (i < 0 || i >= sim_->robot_count()) throw py::index_error("no robot " + std::to_string(i));
    }

    Simulation &sim() { return *sim_; }
    const std::vector<Iteration> &iterations() const { return log_->last; }
    const std::vector<std::string> &choices() const { return choices_; }
    // The telemetry names a heuristic by its repository id (robot/telemetry.c)
    // and an action by its bin: back to the index of the choice, -1 for none.
    int choice_of(int reported) const
    {
        if (set_ids_.empty()) return reported >= 0 && reported < static_cast<int>(choices_.size()) ? reported : -1;
        for (size_t k = 0; k < set_ids_.size(); ++k)
            if (set_ids_[k] == reported) return static_cast<int>(k);
        return -1;
    }
    uint64_t interval_ticks() const { return interval_ticks_; }
    double horizon_s() const { return horizon_s_; }

    py::array_t<uint8_t> render(int px)
    {
        out::MapStyle style = out::map_default_style();
        style.longer_side_px = px;
        out::Surface s = out::render_map(*sim_, style, {});
        cairo_surface_flush(s.get());
        const int w = cairo_image_surface_get_width(s.get());
        const int h = cairo_image_surface_get_height(s.get());
        const int stride = cairo_image_surface_get_stride(s.get());
        const unsigned char *data = cairo_image_surface_get_data(s.get());
        py::array_t<uint8_t> a({h, w, 3});
        auto v = a.mutable_unchecked<3>();
        for (int y = 0; y < h; ++y) {
            const uint32_t *row = reinterpret_cast<const uint32_t *>(data + static_cast<size_t>(y) * static_cast<size_t>(stride));
            for (int x = 0; x < w; ++x) {  // ARGB32, native-endian, opaque
                v(y, x, 0) = static_cast<uint8_t>((row[x] >> 16) & 0xFFu);
                v(y, x, 1) = static_cast<uint8_t>((row[x] >> 8) & 0xFFu);
                v(y, x, 2) = static_cast<uint8_t>(row[x] & 0xFFu);
            }
        }
        return a;
    }

private:
    SimConfig cfg_;
    std::unique_ptr<Simulation> sim_;
    std::unique_ptr<IterationLog> log_;
    uint64_t interval_ticks_ = 1;
    double horizon_s_ = 0.0;
    std::vector<std::string> choices_;
    std::vector<int> set_ids_;  // host[:SET]: the set's repository ids, index order
};

}  // namespace

PYBIND11_MODULE(_core, m)
{
    m.doc() = "The swarmhh simulator (Box2D, the real firmware per robot) as a library";
    m.attr("HOST_CHOICE_NONE") = HAL_HOST_CHOICE_NONE;
    m.def("scenario_presets", &scenario_preset_names);
    m.def("heuristic_label", &out::heuristic_label);
    py::class_<Run>(m, "Run")
        .def(py::init<const std::string &, int, const std::string &, uint64_t, double, bool, bool, double>(),
             py::arg("scenario"), py::arg("robots"), py::arg("controller"), py::arg("seed"), py::arg("seconds"),
             py::arg("noise") = true, py::arg("gap_avoidance") = true, py::arg("interval_s") = 0.0)
        .def("advance", &Run::advance, "tick to the end of the next iteration of every running robot; ticks run")
        .def("tick", [](Run &r) { r.sim().tick(); })
        .def("set_choice",
             [](Run &r, int i, int32_t c) {
                 r.check(i);
                 r.sim().robot(i).set_host_choice(c);
             })
        .def("running", [](const Run &r, int i) { r.check(i); return r.running(i); })
        .def("fallen", [](Run &r, int i) { r.check(i); return r.sim().robot(i).fallen(); })
        .def("failed", [](Run &r, int i) { r.check(i); return r.sim().robot(i).failed(); })
        .def("heuristic", [](Run &r, int i) { r.check(i); return r.sim().robot(i).mind().heuristic; },
             "the heuristic id the robot's telemetry last reported (-1: none yet)")
        .def("organism_size", [](Run &r, int i) { r.check(i); return r.sim().organism_of(i).size(); })
        .def("cleaned_m2", [](Run &r, int i) { r.check(i); return r.sim().robot(i).cleaned_m2(); })
        .def("iteration",
             [](const Run &r, int i) {
                 r.check(i);
                 const Iteration &it = r.iterations()[static_cast<size_t>(i)];
                 return py::make_tuple(it.count, it.state, it.next_state, r.choice_of(it.ran), it.reward, it.time_s);
             },
             "(count, s, s', choice that ran, r_u, time_s) of the robot's last reported iteration")
        .def("render", &Run::render, py::arg("longer_side_px") = 400, "the cleaning map as an H x W x 3 uint8 array")
        .def_property_readonly("robot_count", [](Run &r) { return r.sim().robot_count(); })
        .def_property_readonly("choices", &Run::choices, "the names of the choices in index order: the set's heuristics, or the action bins")
        .def_property_readonly("interval_ticks", &Run::interval_ticks)
        .def_property_readonly("horizon_s", &Run::horizon_s, "the seconds asked for (the run is one tick longer)")
        .def_property_readonly("ticks", [](Run &r) { return r.sim().ticks(); })
        .def_property_readonly("total_ticks", [](Run &r) { return r.sim().total_ticks(); })
        .def_property_readonly("time_s", [](Run &r) { return r.sim().time_s(); })
        .def_property_readonly("falls", [](Run &r) { return r.sim().falls(); })
        .def_property_readonly("team_cleaned_m2", [](Run &r) { return r.sim().team_cleaned_m2(); });
}

// The metrics writer: per-interval figures as metrics.csv (one row per
// interval and robot), team.csv (one row per interval) and metrics.json
// (the run's configuration, layout, every row, totals, falls and radio
// drops). Every file is written atomically (atomic_file.hpp): the CSVs grow
// under temporary names during the run and all three appear at on_finish.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "output/atomic_file.hpp"
#include "output/format.hpp"
#include "sim/simulation.hpp"

namespace swarmhh::sim::output {

class MetricsWriter final : public RunObserver {
public:
    // Files go into `dir`, which must exist by on_start.
    explicit MetricsWriter(std::string dir);

    void on_start(const Simulation &sim) override;
    void on_tick(const Simulation &sim) override;
    void on_interval(const Simulation &sim, const IntervalRow &row) override;
    void on_finish(const Simulation &sim) override;

    // The CSV lines of one row (header excluded), as written.
    static std::string robot_csv_header();
    static std::string team_csv_header();
    static std::string robot_csv_rows(const IntervalRow &row);
    static std::string team_csv_row(const IntervalRow &row);

private:
    struct Fall {
        int robot_id;
        double time_s;
        int episode;
    };
    void note_falls(const Simulation &sim);

    std::string dir_;
    std::unique_ptr<AtomicFile> robots_csv_;
    std::unique_ptr<AtomicFile> team_csv_;
    Json intervals_ = Json::array();
    Json layouts_ = Json::array();  // one per episode (Environment II draws a new one)
    std::vector<Fall> falls_;
    std::vector<bool> seen_fallen_;
    int episode_ = -1;
};

}  // namespace swarmhh::sim::output

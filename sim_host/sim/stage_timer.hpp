// Where a tick's time goes, stage by stage: an opt-in profiling hook for
// the bench (bench/sim_rtf.cpp). The simulation reads no clock of its own
// (DESIGN.md invariant 4): a caller that wants the breakdown hands it a
// clock, and what the clock says is only ever added up here and read back
// by that caller, so it cannot reach a run's outputs.
//
// Timing is exclusive: entering a stage charges the time since the last
// switch to the stage left, so a sensor read inside the firmware's tick
// counts as sensing, not firmware. Timing every HAL call of every robot
// costs two clock reads each, so the hook times one tick in `every` (the
// ticks are alike; the bench scales the shares to the whole run).
#pragma once

#include <array>
#include <cstdint>

namespace swarmhh::sim {

enum class SimStage : uint8_t {
    kPhysics,   // drive and traction, the physics steps, poses, falls, moving obstacles
    kSensing,   // the IR ring and its neighbour index, dirt cameras, gap, GPS, compass, gripper camera
    kFirmware,  // robot_step (or a script) less the HAL calls timed as another stage
    kRadio,     // deliveries, and the firmware's sends and receives
    kCleaning,  // the cleaning heads along this tick's paths
    kOutputs,   // telemetry, interval metrics, observers
    kCount
};
inline constexpr std::array<const char *, static_cast<size_t>(SimStage::kCount)> kSimStageNames = {
    "physics", "sensing", "firmware", "radio", "cleaning", "outputs"};

// A monotonic clock in any unit (the caller converts).
using StageClock = uint64_t (*)();

class StageTimer {
public:
    // Time one tick in `every` (>= 1) with `clock`; a null clock turns timing off.
    void configure(StageClock clock, uint32_t every)
    {
        clock_ = clock;
        every_ = every > 0 ? every : 1;
    }
    void begin_tick(uint64_t tick)
    {
        on_ = clock_ != nullptr && tick % every_ == 0;
        if (!on_) return;
        sampled_++;
        cur_ = SimStage::kOutputs;
        last_ = clock_();
    }
    void end_tick()
    {
        if (!on_) return;
        enter(SimStage::kOutputs);
        on_ = false;
    }
    // Switch to stage `s`; returns the stage left (to switch back to).
    SimStage enter(SimStage s)
    {
        if (!on_) return s;
        const uint64_t t = clock_();
        spent_[static_cast<size_t>(cur_)] += t - last_;
        last_ = t;
        const SimStage left = cur_;
        cur_ = s;
        return left;
    }
    // Clock units spent in each stage over the timed ticks, and how many ticks were timed.
    const std::array<uint64_t, static_cast<size_t>(SimStage::kCount)> &spent() const { return spent_; }
    uint64_t sampled_ticks() const { return sampled_; }

private:
    StageClock clock_ = nullptr;
    uint32_t every_ = 1;
    bool on_ = false;
    SimStage cur_ = SimStage::kOutputs;
    uint64_t last_ = 0;
    uint64_t sampled_ = 0;
    std::array<uint64_t, static_cast<size_t>(SimStage::kCount)> spent_{};
};

// A stage for the lifetime of a scope, then back to the one it interrupted.
class StageScope {
public:
    StageScope(StageTimer &t, SimStage s) : t_(t), left_(t.enter(s)) {}
    ~StageScope() { t_.enter(left_); }
    StageScope(const StageScope &) = delete;
    StageScope &operator=(const StageScope &) = delete;

private:
    StageTimer &t_;
    SimStage left_;
};

}  // namespace swarmhh::sim

// A b2Timer that reads no clock, interposed on the shared Box2D 2.4 library.
//
// Box2D 2.4's b2World::Step times its phases for b2World::GetProfile with
// b2Timer, whose members call gettimeofday: about ten calls per step, three
// steps per control tick. At 1000 robots that was ~11 % of the simulator's
// time (perf: __vdso_gettimeofday under b2Timer::Reset and
// b2Timer::GetMilliseconds). The timers feed b2Profile only: no body,
// contact or solver value depends on them, and the simulator never reads
// the profile. So this executable defines b2Timer's three non-inline
// members itself; libbox2d.so calls them through its PLT, the dynamic
// linker binds those calls to the executable's definitions first, and
// every b2Profile field reads 0. Runs are unchanged (tests/golden).
//
// Linked only against a shared Box2D (sim_host/CMakeLists.txt): against a
// static one the definitions would clash. box2d_set_profiling_timers(true)
// forwards to Box2D's own members again (the bench's before/after figure).
#include <box2d/b2_timer.h>
#include <dlfcn.h>

#include <atomic>

#include "physics/box2d_world.hpp"

namespace {

// Itanium C++ ABI names of the members, and their calling shapes (`this` first).
constexpr const char *kCtorName = "_ZN7b2TimerC1Ev";
constexpr const char *kResetName = "_ZN7b2Timer5ResetEv";
constexpr const char *kMillisName = "_ZNK7b2Timer15GetMillisecondsEv";
using VoidMember = void (*)(b2Timer *);
using MillisMember = float (*)(const b2Timer *);

struct Forward {
    VoidMember ctor = nullptr;
    VoidMember reset = nullptr;
    MillisMember millis = nullptr;
};

Forward g_box2d;                           // Box2D's own members, once looked up
std::atomic<bool> g_forward{false};        // off: no clock is read

}  // namespace

b2Timer::b2Timer()
{
    if (g_forward.load(std::memory_order_relaxed)) {
        g_box2d.ctor(this);
        return;
    }
    m_start_sec = 0;
    m_start_usec = 0;
}

void b2Timer::Reset()
{
    if (g_forward.load(std::memory_order_relaxed)) g_box2d.reset(this);
}

float b2Timer::GetMilliseconds() const
{
    return g_forward.load(std::memory_order_relaxed) ? g_box2d.millis(this) : 0.0f;
}

namespace swarmhh::sim {

bool box2d_timers_silenced()
{
    // The process-wide binding (what libbox2d's PLT resolves to) is ours when
    // the global lookup finds another definition than the one after us.
    void *first = dlsym(RTLD_DEFAULT, kMillisName);
    void *next = dlsym(RTLD_NEXT, kMillisName);
    return first != nullptr && first != next && !g_forward.load(std::memory_order_relaxed);
}

bool box2d_set_profiling_timers(bool on)
{
    if (on && g_box2d.ctor == nullptr) {
        Forward f;
        f.ctor = reinterpret_cast<VoidMember>(dlsym(RTLD_NEXT, kCtorName));
        f.reset = reinterpret_cast<VoidMember>(dlsym(RTLD_NEXT, kResetName));
        f.millis = reinterpret_cast<MillisMember>(dlsym(RTLD_NEXT, kMillisName));
        if (f.ctor == nullptr || f.reset == nullptr || f.millis == nullptr) return false;
        g_box2d = f;
    }
    g_forward.store(on, std::memory_order_relaxed);
    return true;
}

}  // namespace swarmhh::sim

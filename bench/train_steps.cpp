// Gradient steps per second of the host DDQN trainer (tools/train) for
// Fig. 6.1's 13-64-64-64-64-8 network and Table 6.1's batch of 32, on one
// core, with the achieved GFLOP/s of the step's matrix products
// (DdqnTrainer::flops_per_step), and, when PyTorch is installed, the same
// step in PyTorch on the CPU in the same run, as a ratio; then the int8
// network quantised from the trained one against it on all 8192 states
// (argmax agreement, Q error). The transitions are random, with reward 1
// for the heuristic the state's low three bits name. Prints figures,
// never pass/fail (CONVENTIONS.md). The wall clock is read here only,
// never inside the trainer.
//   build/release/bench/swarmhh-bench-train [steps]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ddqn.hpp"
#include "quantise.hpp"

namespace {

// PyTorch's DDQN step for the same shapes, in a child python3, single
// threaded; prints "steps/s" or nothing.
const char *const kTorchScript = R"PY(
import sys, time
try:
    import torch
except ImportError:
    sys.exit(3)
torch.set_num_threads(1)
torch.manual_seed(1)
def net():
    L = [torch.nn.Linear(13, 64), torch.nn.ReLU()]
    for _ in range(3):
        L += [torch.nn.Linear(64, 64), torch.nn.ReLU()]
    L += [torch.nn.Linear(64, 8)]
    return torch.nn.Sequential(*L)
online, target = net(), net()
target.load_state_dict(online.state_dict())
opt = torch.optim.Adam(online.parameters(), lr=0.001, betas=(0.9, 0.999), eps=1e-8)
N = 15000
S = (torch.rand(N, 13) < 0.5).float(); S2 = (torch.rand(N, 13) < 0.5).float()
A = torch.randint(0, 8, (N,)); R = torch.rand(N)
def step():
    i = torch.randint(0, N, (32,))
    s, s2, a, r = S[i], S2[i], A[i], R[i]
    with torch.no_grad():
        best = online(s2).argmax(1, keepdim=True)
        y = r + 0.99 * target(s2).gather(1, best).squeeze(1)
    q = online(s).gather(1, a.unsqueeze(1)).squeeze(1)
    loss = ((q - y) ** 2).mean()
    opt.zero_grad(); loss.backward(); opt.step()
steps = int(sys.argv[1])
for _ in range(100): step()
t = time.perf_counter()
for _ in range(steps): step()
print(steps / (time.perf_counter() - t))
)PY";

double torch_steps_per_s(int steps)
{
    const std::string path = "/tmp/swarmhh_bench_train_torch.py";
    FILE *f = std::fopen(path.c_str(), "w");
    if (f == nullptr) return -1.0;
    std::fputs(kTorchScript, f);
    std::fclose(f);
    const std::string cmd = "python3 " + path + " " + std::to_string(steps) + " 2>/dev/null";
    FILE *p = popen(cmd.c_str(), "r");
    if (p == nullptr) return -1.0;
    double v = -1.0;
    if (std::fscanf(p, "%lf", &v) != 1) v = -1.0;
    pclose(p);
    std::remove(path.c_str());
    return v;
}

} // namespace

int main(int argc, char **argv)
{
    using namespace swarmhh::train;
    const int steps = argc > 1 ? std::atoi(argv[1]) : 3000;
    DdqnConfig cfg = ddqn_default_config();
    DdqnTrainer t(cfg);
    Rng rng(7);
    for (std::size_t i = 0; i < cfg.replay_capacity; ++i) { // a full memory of random transitions
        Eigen::VectorXf s(13), s2(13);
        for (int k = 0; k < 13; ++k) {
            s(k) = static_cast<float>(rng.below(2));
            s2(k) = static_cast<float>(rng.below(2));
        }
        // reward 1 for heuristic (state mod 8), so that the trained network has something to rank
        const int a = static_cast<int>(rng.below(8));
        const int want = static_cast<int>(s(0) + 2.0f * s(1) + 4.0f * s(2));
        t.observe(s, a, a == want ? 1.0f : 0.0f, s2);
    }
    for (int i = 0; i < 100; ++i) t.train_step(); // warm-up
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < steps; ++i) t.train_step();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = steps / wall;
    std::printf("swarmhh DDQN trainer (Eigen %d.%d.%d, one thread): 13-64-64-64-64-8, batch %zu, replay %zu, %d steps\n",
                EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, cfg.batch, cfg.replay_capacity, steps);
    std::printf("  %.0f gradient steps/s, %.1f us/step, %.2f GFLOP/s (%.2f MFLOP of matrix products per step)\n", rate,
                1e6 / rate, rate * t.flops_per_step() / 1e9, t.flops_per_step() / 1e6);
    // Post-training quantisation of the trained network (quantise.hpp's
    // calibration: all 8192 states), against the float network on them.
    const Eigen::MatrixXf states = all_binary_inputs(13);
    for (int per_channel = 1; per_channel >= 0; --per_channel) {
        QuantOptions opt;
        opt.per_channel = per_channel != 0;
        const QuantNet q = quantise(t.online(), states, opt);
        const Eigen::MatrixXf qf = t.online().predict(states);
        double worst = 0.0, sum = 0.0;
        for (Eigen::Index c = 0; c < states.cols(); ++c) {
            const std::vector<int8_t> qi = reference_forward(q, quantise_input(q, states.col(c)));
            for (Eigen::Index h = 0; h < qf.rows(); ++h) {
                const double e = std::abs(static_cast<double>(qi[static_cast<std::size_t>(h)]) * q.output_scale - qf(h, c));
                worst = std::max(worst, e);
                sum += e;
            }
        }
        std::printf("  int8 (%s) vs float after these steps, all 8192 states: argmax agreement %.2f %%, "
                    "|Q error| mean %.4f max %.4f (output range ±%.3f, s_y %.5f)\n",
                    per_channel != 0 ? "per channel" : "per layer", 100.0 * argmax_agreement(t.online(), q, states),
                    sum / static_cast<double>(qf.size()), worst, 127.0 * q.output_scale, q.output_scale);
    }
    const double torch = torch_steps_per_s(steps);
    if (torch > 0.0) {
        std::printf("  PyTorch (CPU, one thread), the same step: %.0f steps/s; Eigen / PyTorch = %.2f\n", torch,
                    rate / torch);
    } else {
        std::printf("  PyTorch: not installed (import torch failed), comparison skipped\n");
    }
    return 0;
}

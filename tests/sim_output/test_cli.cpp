// Tests of sim_host/app/main.cpp: the swarmhh-sim command, run as a child
// process. Wrong flags, values, scenarios and configurations exit 2 naming
// what is wrong and write nothing; a real run writes every output and its
// completion marker; --out is refused when it holds files and replaced whole
// with --replace; a run stopped by SIGTERM leaves --out as it was; runs are
// reproducible; the progress bar shows only on a terminal.
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <regex>

#ifndef SWARMHH_SIM_EXE
#error "SWARMHH_SIM_EXE: the path of swarmhh-sim, from the build"
#endif

#include "output/format.hpp"
#include "output_support.hpp"

using namespace out_test;
using swarmhh::sim::output::Json;

namespace {

struct Result {
    int status = -1;  // exit status, or -1 if it did not exit normally
    std::string out, err;
};

// Run swarmhh-sim with `args`, stdout and stderr to files (not a terminal),
// in the working folder `cwd` when one is given.
Result run_sim(const std::vector<std::string> &args, const ScratchDir &scratch, const std::string &cwd = "")
{
    const std::string out_path = scratch / ".stdout", err_path = scratch / ".stderr";
    std::vector<std::string> argv_s = {SWARMHH_SIM_EXE};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char *> argv;
    for (auto &a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        const int o = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int in = open("/dev/null", O_RDONLY);
        if (o < 0 || e < 0 || in < 0) _exit(127);
        if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(127);
        dup2(o, 1);
        dup2(e, 2);
        dup2(in, 0);
        execv(argv[0], argv.data());
        _exit(127);
    }
    int st = 0;
    waitpid(pid, &st, 0);
    Result r;
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.out = read_file(out_path);
    r.err = read_file(err_path);
    std::remove(out_path.c_str());
    std::remove(err_path.c_str());
    return r;
}

// Run it with stdout and stderr on a pseudo-terminal; returns what it drew.
Result run_sim_on_tty(const std::vector<std::string> &args)
{
    std::vector<std::string> argv_s = {SWARMHH_SIM_EXE};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char *> argv;
    for (auto &a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    int master = -1;
    const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
    if (pid < 0) fail_msg("forkpty failed");
    if (pid == 0) {
        execv(argv[0], argv.data());
        _exit(127);
    }
    Result r;
    char buf[4096];
    for (;;) {
        const ssize_t n = read(master, buf, sizeof buf);
        if (n <= 0) break;  // EIO once the child has closed the terminal
        r.out.append(buf, static_cast<size_t>(n));
    }
    close(master);
    int st = 0;
    waitpid(pid, &st, 0);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

bool contains(const std::string &hay, const std::string &needle) { return hay.find(needle) != std::string::npos; }

// A bad invocation: exit 2, `name` in the message, no output folder.
void expect_usage_error(const std::vector<std::string> &args, const std::string &name)
{
    ScratchDir scratch;
    std::vector<std::string> a = args;
    a.push_back("--out");
    a.push_back(scratch / "run");
    const Result r = run_sim(a, scratch);
    if (r.status != 2) fail_msg("exit status %d, not 2; stderr: %s", r.status, r.err.c_str());
    if (!contains(r.err, name)) fail_msg("stderr does not name '%s': %s", name.c_str(), r.err.c_str());
    assert_true(r.out.empty());
    assert_false(exists(scratch / "run"));
}

const std::vector<std::string> kShortRun = {"--seconds", "120", "--robots", "3", "--snapshot", "60", "--trajectories"};

std::vector<std::string> with_out(std::vector<std::string> args, const std::string &dir)
{
    args.push_back("--out");
    args.push_back(dir);
    return args;
}

}  // namespace

static void test_an_unknown_flag_is_named_and_exits_2(void **) { expect_usage_error({"--bogus-flag"}, "--bogus-flag"); }

static void test_a_bad_value_is_named_and_exits_2(void **)
{
    expect_usage_error({"--robots", "many"}, "--robots");
    expect_usage_error({"--radio-loss", "1.5"}, "--radio-loss");
    expect_usage_error({"--radio-key", "0011"}, "radio_key");
    expect_usage_error({"--attacker", "insider"}, "attacker");
    expect_usage_error({"--attacker", "outsider:fast"}, "attacker");
    expect_usage_error({"--dirt", "muddy"}, "--dirt");
    expect_usage_error({"--seconds", "-5"}, "seconds");
    expect_usage_error({"--snapshot", "10,500", "--seconds", "100"}, "--snapshot");
}

static void test_an_unknown_preset_is_named_and_exits_2(void **)
{
    expect_usage_error({"--scenario", "volcano"}, "volcano");
}

static void test_a_bad_scenario_file_is_named_and_exits_2(void **)
{
    ScratchDir files;
    const std::string toml = files / "bad.toml";
    {
        std::ofstream f(toml);
        f << "preset = \"gaps\"\nwdth_m = 9.0\n";
    }
    expect_usage_error({"--scenario", toml}, "wdth_m");
    expect_usage_error({"--scenario", toml}, toml);
    expect_usage_error({"--scenario", files / "missing.json"}, "missing.json");
}

static void test_an_invalid_configuration_is_explained_and_exits_2(void **)
{
    expect_usage_error({"--robots", "0"}, "robots");
    expect_usage_error({"--controller", "fixed:dancing"}, "dancing");
    expect_usage_error({"--controller", "mab:xx"}, "'xx' is not a selection");
    expect_usage_error({"--controller", "mab:rw:gr"}, "two selection methods");
    expect_usage_error({"--controller", "mab:vote:maxsum"}, "two decision methods");
    expect_usage_error({"--controller", "mab:9:5"}, "two heuristic sets");
    expect_usage_error({"--controller", "mab:gamma=-1"}, "gamma must be");
    expect_usage_error({"--controller", "mab:gamma=x"}, "gamma must be");
    expect_usage_error({"--controller", "mab:ucb=all:ucb=ran"}, "two ucb readings");
    expect_usage_error({"--controller", "mab:ucb=some"}, "ucb=ran|all");
    expect_usage_error({"--fail", "0@10"}, "--fail");
    expect_usage_error({"--fail", "6@10"}, "failures: robot 6");
    expect_usage_error({"--fail", "2@x"}, "--fail");
    expect_usage_error({"--physics", "bullet"}, "physics: unknown backend 'bullet' (have: box2d, ode)");
    expect_usage_error({"--scenario", "gaps", "--width", "3"}, "gaps");  // four gaps cannot fit in 3 m
}

static void test_obstacles_that_no_longer_fit_beside_the_team_say_how_to_resize(void **)
{
    // The start area grows with the team; at 30 robots the 50 pillars of
    // the 20 m preset no longer fit beside it. The message says so, names
    // the flags, and gives a size that fits this run.
    const std::vector<std::string> args = {"--scenario", "obstacles", "--robots", "30"};
    expect_usage_error(args, "once the start area of 30 robots (radius 3.4 m) is kept clear");
    expect_usage_error(args, "make the arena larger (--width and --height");
    expect_usage_error(args, "; --width 21 --height 21 fits this run");
    ScratchDir scratch;
    std::vector<std::string> fits = args;
    fits.insert(fits.end(), {"--width", "21", "--height", "21", "--seconds", "1", "--out", scratch / "run"});
    assert_int_equal(run_sim(fits, scratch).status, 0);
}

static void test_a_negative_robot_count_is_one_error_naming_the_flag(void **)
{
    ScratchDir scratch;
    const Result r = run_sim({"--robots", "-3", "--out", scratch / "run"}, scratch);
    assert_int_equal(r.status, 2);
    if (!contains(r.err, "--robots: must be a whole number >= 1, not '-3'")) fail_msg("stderr: %s", r.err.c_str());
    assert_false(contains(r.err, "robot_controllers"));  // no second error caused by the first
    assert_false(exists(scratch / "run"));
}

static void test_unknown_heuristic_names_are_answered_with_the_names(void **)
{
    expect_usage_error({"--controller", "fixed:explore"}, "did you mean 'exploring'?");
    expect_usage_error({"--controller", "fixed:explore"}, "heuristic names: bridging_h, sweeping, exploring");
    expect_usage_error({"--controller", "random:exploring,foo"}, "no heuristic named 'foo'");
}

static void test_an_out_that_cannot_be_written_exits_2_with_a_sentence(void **)
{
    ScratchDir scratch;
    const std::string file = scratch / "a_file";
    std::ofstream(file) << "not a folder\n";
    const Result under = run_sim({"--seconds", "1", "--out", file + "/run"}, scratch);
    assert_int_equal(under.status, 2);
    if (!contains(under.err, "--out: cannot create the folder " + file) || !contains(under.err, "choose another --out"))
        fail_msg("stderr: %s", under.err.c_str());
    const Result onto = run_sim({"--seconds", "1", "--out", file}, scratch);
    assert_int_equal(onto.status, 2);
    if (!contains(onto.err, "--out: " + file + " exists and is not a folder")) fail_msg("stderr: %s", onto.err.c_str());
    assert_true(read_file(file) == "not a folder\n");
}

// Every file of `dir` with its bytes.
std::vector<std::pair<std::string, std::string>> snapshot_of(const std::string &dir)
{
    std::vector<std::pair<std::string, std::string>> v;
    for (const auto &f : list_dir(dir)) v.emplace_back(f, read_file(dir + "/" + f));
    return v;
}

static void test_a_non_empty_out_is_refused_naming_replace(void **)
{
    ScratchDir scratch;
    const std::string dir = scratch / "run";
    assert_int_equal(run_sim(with_out(kShortRun, dir), scratch).status, 0);
    const auto before = snapshot_of(dir);
    // A second run into the same folder, without the snapshot: it would
    // have left the first run's snapshot beside its own metrics.
    const Result r = run_sim({"--seconds", "60", "--seed", "2", "--out", dir}, scratch);
    assert_int_equal(r.status, 2);
    if (!contains(r.err, "--out: " + dir + " already holds files") || !contains(r.err, "pass --replace"))
        fail_msg("stderr: %s", r.err.c_str());
    assert_true(snapshot_of(dir) == before);
    // An empty folder is taken as it is.
    fs::create_directory(scratch / "empty");
    assert_int_equal(run_sim({"--seconds", "40", "--out", scratch / "empty"}, scratch).status, 0);
    assert_true(exists(scratch / "empty/complete.json"));
}

static void test_the_current_folder_and_its_parents_are_refused_even_with_replace(void **)
{
    ScratchDir scratch;
    const std::string here = scratch / "work";
    fs::create_directories(here);  // "sub" below is only ever lexical, except the last run
    std::ofstream(here + "/notes.txt") << "the user's own file\n";
    const auto before = snapshot_of(here);
    // "." and ".." name no folder a run could replace, with or without --replace.
    for (const std::string out : {".", "./", "..", "sub/..", "sub/../.."}) {
        for (const bool replace : {false, true}) {
            std::vector<std::string> a = {"--seconds", "1", "--out", out};
            if (replace) a.push_back("--replace");
            const Result r = run_sim(a, scratch, here);
            if (r.status != 2 || !contains(r.err, "--out: " + out + " is not a folder a run can replace"))
                fail_msg("--out %s%s: exit %d, stderr: %s", out.c_str(), replace ? " --replace" : "", r.status,
                         r.err.c_str());
        }
    }
    // The same folders by absolute path: --replace would have swapped the
    // caller's working folder (or its parent) away.
    for (const std::string &out : {here, here + "/", scratch.str(), here + "/sub/.."}) {
        const Result r = run_sim({"--seconds", "1", "--replace", "--out", out}, scratch, here);
        if (r.status != 2 || !contains(r.err, "--out: " + out + " is the current folder or holds it"))
            fail_msg("--out %s --replace: exit %d, stderr: %s", out.c_str(), r.status, r.err.c_str());
    }
    // Without --replace the non-empty working folder is refused as any other.
    const Result plain = run_sim({"--seconds", "1", "--out", here}, scratch, here);
    assert_int_equal(plain.status, 2);
    assert_true(snapshot_of(here) == before);
    assert_true(list_dir(scratch.str()) == std::vector<std::string>{"work"});  // no sibling left behind
    // A folder inside the working folder is fine.
    assert_int_equal(run_sim({"--seconds", "40", "--out", "sub/run"}, scratch, here).status, 0);
    assert_true(exists(here + "/sub/run/complete.json"));
}

static void test_replace_swaps_in_the_whole_new_folder(void **)
{
    ScratchDir scratch;
    const std::string dir = scratch / "run";
    assert_int_equal(run_sim(with_out(kShortRun, dir), scratch).status, 0);
    const std::string old_csv = read_file(dir + "/metrics.csv");
    const Result r = run_sim({"--seconds", "80", "--seed", "2", "--replace", "--out", dir}, scratch);
    assert_int_equal(r.status, 0);
    // Only the new run's files: the old snapshot is gone, nothing is mixed.
    const std::vector<std::string> want = {"complete.json", "final.png", "metrics.csv",
                                           "metrics.json",  "team.csv",  "telemetry.lcmlog"};
    assert_true(list_dir(dir) == want);
    assert_true(read_file(dir + "/metrics.csv") != old_csv);
    assert_int_equal(read_csv(dir + "/team.csv").size(), 1 + 2);
    // The marker lists exactly the other files, with their sizes.
    const Json marker = Json::parse(read_file(dir + "/complete.json"));
    assert_true(marker["complete"].get<bool>());
    assert_int_equal(marker["files"].size(), want.size() - 1);
    for (const auto &f : want)
        if (f != "complete.json") assert_int_equal(marker["files"][f].get<uintmax_t>(), fs::file_size(dir + "/" + f));
    assert_true(list_dir(scratch.str()) == std::vector<std::string>{"run"});  // no temporary sibling left
}

// Start swarmhh-sim with `args` (output to /dev/null) and return its pid.
pid_t start_sim(const std::vector<std::string> &args)
{
    std::vector<std::string> argv_s = {SWARMHH_SIM_EXE};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char *> argv;
    for (auto &a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        const int null = open("/dev/null", O_RDWR);
        if (null < 0) _exit(127);
        dup2(null, 0);
        dup2(null, 1);
        dup2(null, 2);
        execv(argv[0], argv.data());
        _exit(127);
    }
    return pid;
}

// Block until the run in `parent` has written interval rows into its
// temporary folder (inotify: a write under the hidden sibling), at most 60 s.
void wait_until_rows_are_written(const std::string &parent)
{
    const int fd = inotify_init1(IN_CLOEXEC);
    if (fd < 0) fail_msg("inotify_init1 failed");
    if (inotify_add_watch(fd, parent.c_str(), IN_CREATE) < 0) fail_msg("inotify_add_watch failed");
    bool watching_partial = false;
    for (int events = 0; events < 100000; ++events) {
        struct pollfd p = {fd, POLLIN, 0};
        if (poll(&p, 1, 60000) != 1) fail_msg("no output from the run within 60 s");
        alignas(struct inotify_event) char buf[4096];
        const ssize_t n = read(fd, buf, sizeof buf);
        for (ssize_t at = 0; at < n;) {
            const auto *ev = reinterpret_cast<const struct inotify_event *>(buf + at);
            const std::string name = ev->len > 0 ? ev->name : "";
            if (!watching_partial && name.find(".partial-") != std::string::npos) {
                inotify_add_watch(fd, (parent + "/" + name).c_str(), IN_MODIFY);
                watching_partial = true;
            } else if (watching_partial && (ev->mask & IN_MODIFY) && name == ".metrics.csv.partial") {
                close(fd);
                return;  // a row was flushed: the run is mid-way
            }
            at += static_cast<ssize_t>(sizeof(struct inotify_event) + ev->len);
        }
    }
    fail_msg("too many file events without a metrics row");
}

int stop_with_sigterm(pid_t pid)
{
    kill(pid, SIGTERM);
    int st = 0;
    waitpid(pid, &st, 0);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static void test_sigterm_mid_run_leaves_nothing_half_written(void **)
{
    ScratchDir scratch;
    const std::string dir = scratch / "run";
    // A fresh --out: afterwards it does not exist, and nothing else does.
    const pid_t pid = start_sim({"--seconds", "100000", "--robots", "20", "--quiet", "--out", dir});
    wait_until_rows_are_written(scratch.str());
    assert_int_equal(stop_with_sigterm(pid), 128 + SIGTERM);
    assert_false(exists(dir));
    assert_true(list_dir(scratch.str()).empty());  // no .partial folder or files

    // A --replace run stopped mid-way leaves the earlier run whole.
    assert_int_equal(run_sim(with_out(kShortRun, dir), scratch).status, 0);
    const auto before = snapshot_of(dir);
    const pid_t again = start_sim({"--seconds", "100000", "--robots", "20", "--quiet", "--replace", "--out", dir});
    wait_until_rows_are_written(scratch.str());
    assert_int_equal(stop_with_sigterm(again), 128 + SIGTERM);
    assert_true(snapshot_of(dir) == before);
    assert_true(exists(dir + "/complete.json"));
    assert_true(list_dir(scratch.str()) == std::vector<std::string>{"run"});
}

// dqn: --save-policy writes each robot's acting model and its trainer's
// state; --load-policy takes them back, and refuses a truncated model, a
// corrupted trainer state and a model trained for another set, naming the
// file and the problem, without starting the run.
static void test_dqn_models_are_saved_loaded_and_bad_ones_refused_by_name(void **)
{
    ScratchDir scratch;
    const std::string pol = scratch / "pol";
    const std::vector<std::string> base = {"--scenario", "gaps", "--controller", "dqn", "--quiet"};
    std::vector<std::string> a = base;
    for (const char *x : {"--seconds", "600", "--dqn-blob-steps", "10", "--save-policy"}) a.push_back(x);
    a.push_back(pol);
    Result r = run_sim(with_out(a, scratch / "first"), scratch);
    assert_int_equal(r.status, 0);
    // Which robots were sent a model: the ones with a model file.
    std::vector<int> with_model;
    for (int id = 1; id <= 5; ++id) {
        assert_true(exists(pol + "/robot_" + std::to_string(id) + ".ddqn"));
        if (exists(pol + "/robot_" + std::to_string(id) + ".nnmb")) with_model.push_back(id);
        else assert_true(contains(r.err, "robot " + std::to_string(id) + " was sent no model"));
    }
    assert_false(with_model.empty());
    const std::string one = std::to_string(with_model.front());
    std::vector<std::string> load = base;
    for (const char *x : {"--seconds", "20", "--load-policy"}) load.push_back(x);
    load.push_back(pol + ":" + one);
    r = run_sim(with_out(load, scratch / "again"), scratch);
    if (r.status != 0) fail_msg("exit %d: %s", r.status, r.err.c_str());
    // A truncated model.
    const std::string model = pol + "/robot_" + one + ".nnmb";
    const std::string bytes = read_file(model);
    {
        FILE *f = std::fopen(model.c_str(), "wb");
        std::fwrite(bytes.data(), 1, bytes.size() / 2, f);
        std::fclose(f);
    }
    r = run_sim(with_out(load, scratch / "bad1"), scratch);
    assert_int_equal(r.status, 2);
    assert_true(contains(r.err, "model " + model + ": truncated"));
    assert_false(exists(scratch / "bad1"));
    {
        FILE *f = std::fopen(model.c_str(), "wb");
        std::fwrite(bytes.data(), 1, bytes.size(), f);
        std::fclose(f);
    }
    // A corrupted trainer state.
    const std::string state = pol + "/robot_" + one + ".ddqn";
    std::string sb = read_file(state);
    sb[sb.size() / 2] = static_cast<char>(sb[sb.size() / 2] ^ 0x20);
    {
        FILE *f = std::fopen(state.c_str(), "wb");
        std::fwrite(sb.data(), 1, sb.size(), f);
        std::fclose(f);
    }
    r = run_sim(with_out(load, scratch / "bad2"), scratch);
    assert_int_equal(r.status, 2);
    assert_true(contains(r.err, "trainer state " + state + ": CRC mismatch"));
    // Without training the model alone is enough.
    std::vector<std::string> off = load;
    off.push_back("--dqn-train");
    off.push_back("off");
    r = run_sim(with_out(off, scratch / "off"), scratch);
    if (r.status != 0) fail_msg("exit %d: %s", r.status, r.err.c_str());
    // A model trained for another set.
    std::vector<std::string> five = load;
    five[3] = "dqn:5";
    r = run_sim(with_out(five, scratch / "bad3"), scratch);
    assert_int_equal(r.status, 2);
    assert_true(contains(r.err, "the run's robots choose among heuristics 'bridging_h,sweeping,exploring,flocking,circling'"));
    // A model for dqn is no policy for q.
    std::vector<std::string> q = load;
    q[3] = "q";
    r = run_sim(with_out(q, scratch / "bad4"), scratch);
    assert_int_equal(r.status, 2);
    assert_true(contains(r.err, "robot_" + one + ".qpol: cannot read"));
}

static void test_help_documents_every_flag(void **)
{
    ScratchDir scratch;
    const Result r = run_sim({"--help"}, scratch);
    assert_int_equal(r.status, 0);
    for (const char *flag : {"--scenario", "--robots", "--controller", "--seconds", "--seed", "--out", "--snapshot",
                             "--trajectories", "--no-noise", "--no-gap-avoidance", "--no-collision-avoidance",
                             "--radio-loss", "--radio-latency-ms", "--radio-bandwidth", "--radio-range", "--physics",
                             "--interval", "--width", "--height", "--dirt", "--quiet", "--image-px", "--version",
                             "--dqn-train", "--dqn-blob-steps", "--load-policy", "--save-policy", "--radio-key",
                             "--attacker"})
        if (!contains(r.out, flag)) fail_msg("--help does not mention %s", flag);
    assert_true(contains(r.out, "gaps_obstacles"));  // the preset names
    assert_true(contains(r.out, "--replace"));
    // The names a controller spec takes, and what each set holds.
    assert_true(contains(r.out, "Heuristic names: bridging_h, sweeping, exploring, flocking, circling, raster_h, "
                                "raster_v, neighbourhood, bridging_v"));
    assert_true(contains(r.out, "8 = Table 7.2 (bridging_h,raster_h,circling,neighbourhood,raster_v,flocking,"
                                "sweeping,exploring)"));
    assert_true(contains(r.out, "5 = bridging_h,sweeping,exploring,flocking,circling"));
}

static void test_a_short_run_writes_every_output_and_a_summary(void **)
{
    ScratchDir scratch;
    const std::string dir = scratch / "runs/short";  // nested: created
    const Result r = run_sim(with_out(kShortRun, dir), scratch);
    assert_int_equal(r.status, 0);
    assert_true(r.err.empty());  // not a terminal: no progress bar
    const std::vector<std::string> want = {"complete.json", "final.png",   "metrics.csv",           "metrics.json",
                                           "snapshot_0000060s.png", "team.csv", "telemetry.lcmlog"};
    assert_true(list_dir(dir) == want);  // and no temporary files
    for (const auto &f : want) assert_true(fs::file_size(dir + "/" + f) > 100);
    assert_int_equal(read_csv(dir + "/metrics.csv").size(), 1 + 3 * 3);  // 3 intervals × 3 robots
    assert_int_equal(read_csv(dir + "/team.csv").size(), 1 + 3);
    const std::regex summary("swarmhh-sim: empty, 3 robots, fixed:exploring, 120 s, seed 1: team cleaned [0-9]+\\.[0-9] "
                             "m\xc2\xb2 \\([0-9]+\\.[0-9] units\\), falls 0, messages 0 sent / 0 dropped -> " +
                             dir + "\n");
    if (!std::regex_match(r.out, summary)) fail_msg("summary: %s", r.out.c_str());
}

static void test_the_same_flags_give_identical_files_and_another_seed_differs(void **)
{
    ScratchDir scratch;
    const std::vector<std::string> args = {"--scenario", "gaps_obstacles", "--seconds", "90", "--robots", "4",
                                           "--snapshot", "30", "--trajectories", "--radio-loss", "0.1"};
    const std::string a = scratch / "a", b = scratch / "b", c = scratch / "c";
    assert_int_equal(run_sim(with_out(args, a), scratch).status, 0);
    assert_int_equal(run_sim(with_out(args, b), scratch).status, 0);
    std::vector<std::string> other = args;
    other.insert(other.end(), {"--seed", "2"});
    assert_int_equal(run_sim(with_out(other, c), scratch).status, 0);
    const auto files = list_dir(a);
    assert_int_equal(files.size(), 7);
    assert_true(files == list_dir(b));
    for (const auto &f : files)
        if (read_file(a + "/" + f) != read_file(b + "/" + f)) fail_msg("%s differs between identical runs", f.c_str());
    assert_true(read_file(a + "/metrics.csv") != read_file(c + "/metrics.csv"));
}

// The physics backend: --physics, or a scenario file's `physics` key
// (the flag wins); metrics.json records it, and ODE's parameters only on
// ODE. Two ODE runs in two processes write identical files.
static void test_the_physics_backend_is_chosen_recorded_and_ode_runs_repeat(void **)
{
    ScratchDir scratch;
    const std::string toml = scratch / "ode_gaps.toml";
    {
        std::ofstream f(toml);
        f << "preset = \"gaps\"\nphysics = \"ode\"\n";
    }
    auto backend_of = [](const std::string &dir) {
        const Json m = Json::parse(read_file(dir + "/metrics.json"));
        return std::make_pair(m["config"]["physics"]["backend"].get<std::string>(),
                              m["config"]["physics"].contains("ode"));
    };
    const std::vector<std::string> base = {"--seconds", "30", "--robots", "3"};
    std::vector<std::string> ode_flag = base, from_file = base, flag_wins = base;
    ode_flag.insert(ode_flag.end(), {"--scenario", "gaps", "--physics", "ode"});
    from_file.insert(from_file.end(), {"--scenario", toml});
    flag_wins.insert(flag_wins.end(), {"--scenario", toml, "--physics", "box2d"});
    const std::string a = scratch / "a", b = scratch / "b", c = scratch / "c", d = scratch / "d", e = scratch / "e";
    assert_int_equal(run_sim(with_out(ode_flag, a), scratch).status, 0);
    assert_int_equal(run_sim(with_out(ode_flag, b), scratch).status, 0);
    assert_int_equal(run_sim(with_out(from_file, c), scratch).status, 0);
    assert_int_equal(run_sim(with_out(flag_wins, d), scratch).status, 0);
    std::vector<std::string> plain = base;
    plain.insert(plain.end(), {"--scenario", "gaps"});
    assert_int_equal(run_sim(with_out(plain, e), scratch).status, 0);
    assert_true(backend_of(a) == std::make_pair(std::string("ode"), true));
    assert_true(backend_of(c) == std::make_pair(std::string("ode"), true));
    assert_true(backend_of(d) == std::make_pair(std::string("box2d"), false));
    assert_true(backend_of(e) == std::make_pair(std::string("box2d"), false));  // the default
    for (const auto &f : list_dir(a))
        if (read_file(a + "/" + f) != read_file(b + "/" + f)) fail_msg("%s differs between identical ODE runs", f.c_str());
    assert_true(read_file(a + "/metrics.csv") != read_file(e + "/metrics.csv"));  // another world
    // A scenario file's unknown backend is named with the choices.
    const std::string bad = scratch / "bad.toml";
    {
        std::ofstream f(bad);
        f << "preset = \"gaps\"\nphysics = \"bullet\"\n";
    }
    expect_usage_error({"--scenario", bad}, "'bullet' is not one of: box2d, ode");
}

static void test_the_progress_bar_shows_only_on_a_terminal_and_changes_nothing(void **)
{
    ScratchDir scratch;
    const std::string tty_dir = scratch / "tty", file_dir = scratch / "file", quiet_dir = scratch / "quiet";
    const Result tty = run_sim_on_tty(with_out(kShortRun, tty_dir));
    assert_int_equal(tty.status, 0);
    assert_true(contains(tty.out, "100.0 %"));
    assert_true(contains(tty.out, "t = 120 / 120 s"));
    assert_true(contains(tty.out, "x real time"));
    assert_true(contains(tty.out, "team cleaned"));  // the summary, on the same terminal
    const Result quiet = run_sim_on_tty(with_out([] { auto a = kShortRun; a.push_back("--quiet"); return a; }(), quiet_dir));
    assert_int_equal(quiet.status, 0);
    assert_false(contains(quiet.out, "%"));
    assert_int_equal(run_sim(with_out(kShortRun, file_dir), scratch).status, 0);
    for (const auto &f : list_dir(file_dir)) {
        assert_true(read_file(tty_dir + "/" + f) == read_file(file_dir + "/" + f));
        assert_true(read_file(quiet_dir + "/" + f) == read_file(file_dir + "/" + f));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_an_unknown_flag_is_named_and_exits_2),
        cmocka_unit_test(test_a_bad_value_is_named_and_exits_2),
        cmocka_unit_test(test_an_unknown_preset_is_named_and_exits_2),
        cmocka_unit_test(test_a_bad_scenario_file_is_named_and_exits_2),
        cmocka_unit_test(test_an_invalid_configuration_is_explained_and_exits_2),
        cmocka_unit_test(test_obstacles_that_no_longer_fit_beside_the_team_say_how_to_resize),
        cmocka_unit_test(test_a_negative_robot_count_is_one_error_naming_the_flag),
        cmocka_unit_test(test_unknown_heuristic_names_are_answered_with_the_names),
        cmocka_unit_test(test_an_out_that_cannot_be_written_exits_2_with_a_sentence),
        cmocka_unit_test(test_a_non_empty_out_is_refused_naming_replace),
        cmocka_unit_test(test_the_current_folder_and_its_parents_are_refused_even_with_replace),
        cmocka_unit_test(test_replace_swaps_in_the_whole_new_folder),
        cmocka_unit_test(test_sigterm_mid_run_leaves_nothing_half_written),
        cmocka_unit_test(test_help_documents_every_flag),
        cmocka_unit_test(test_a_short_run_writes_every_output_and_a_summary),
        cmocka_unit_test(test_the_same_flags_give_identical_files_and_another_seed_differs),
        cmocka_unit_test(test_the_physics_backend_is_chosen_recorded_and_ode_runs_repeat),
        cmocka_unit_test(test_the_progress_bar_shows_only_on_a_terminal_and_changes_nothing),
        cmocka_unit_test(test_dqn_models_are_saved_loaded_and_bad_ones_refused_by_name),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

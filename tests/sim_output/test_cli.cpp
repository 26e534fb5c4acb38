// Tests of sim_host/app/main.cpp: the swarmhh-sim command, run as a child
// process. Wrong flags, values, scenarios and configurations exit 2 naming
// what is wrong and write nothing; a real run writes every output; runs are
// reproducible; the progress bar shows only on a terminal.
#include <fcntl.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <regex>

#ifndef SWARMHH_SIM_EXE
#error "SWARMHH_SIM_EXE: the path of swarmhh-sim, from the build"
#endif

#include "output_support.hpp"

using namespace out_test;

namespace {

struct Result {
    int status = -1;  // exit status, or -1 if it did not exit normally
    std::string out, err;
};

// Run swarmhh-sim with `args`, stdout and stderr to files (not a terminal).
Result run_sim(const std::vector<std::string> &args, const ScratchDir &scratch)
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
    expect_usage_error({"--physics", "ode"}, "ode");
    expect_usage_error({"--scenario", "gaps", "--width", "3"}, "gaps");  // four gaps cannot fit in 3 m
}

static void test_help_documents_every_flag(void **)
{
    ScratchDir scratch;
    const Result r = run_sim({"--help"}, scratch);
    assert_int_equal(r.status, 0);
    for (const char *flag : {"--scenario", "--robots", "--controller", "--seconds", "--seed", "--out", "--snapshot",
                             "--trajectories", "--no-noise", "--no-gap-avoidance", "--no-collision-avoidance",
                             "--radio-loss", "--radio-latency-ms", "--radio-bandwidth", "--radio-range", "--physics",
                             "--interval", "--width", "--height", "--dirt", "--quiet", "--image-px", "--version"})
        if (!contains(r.out, flag)) fail_msg("--help does not mention %s", flag);
    assert_true(contains(r.out, "gaps_obstacles"));  // the preset names
}

static void test_a_short_run_writes_every_output_and_a_summary(void **)
{
    ScratchDir scratch;
    const std::string dir = scratch / "runs/short";  // nested: created
    const Result r = run_sim(with_out(kShortRun, dir), scratch);
    assert_int_equal(r.status, 0);
    assert_true(r.err.empty());  // not a terminal: no progress bar
    const std::vector<std::string> want = {"final.png",   "metrics.csv",           "metrics.json",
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
    assert_int_equal(files.size(), 6);
    assert_true(files == list_dir(b));
    for (const auto &f : files)
        if (read_file(a + "/" + f) != read_file(b + "/" + f)) fail_msg("%s differs between identical runs", f.c_str());
    assert_true(read_file(a + "/metrics.csv") != read_file(c + "/metrics.csv"));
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
        cmocka_unit_test(test_help_documents_every_flag),
        cmocka_unit_test(test_a_short_run_writes_every_output_and_a_summary),
        cmocka_unit_test(test_the_same_flags_give_identical_files_and_another_seed_differs),
        cmocka_unit_test(test_the_progress_bar_shows_only_on_a_terminal_and_changes_nothing),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

// Tests of sim_host/output/policy_file.cpp: robot_<id>.qpol names; a
// written policy reads back bit for bit, atomically; a truncated file, a
// file of another heuristic set, encoding or learner parameters, a
// corrupted file and a missing one are errors that name the file and the
// problem; a tool's read needs no expectation.
#include "output/policy_file.hpp"

#include <fstream>
#include <stdexcept>

#include "output_support.hpp"

using namespace out_test;
using namespace swarmhh::sim::output;

namespace {

// A learnt-looking k-heuristic table over vectors it owns.
struct Table {
    std::vector<float> q;
    std::vector<std::uint16_t> visits;
    hh_qtable_t t{};
    Table(unsigned k, std::uint32_t seed, hh_qtable_config_t c = hh_qtable_default_config())
        : q(HH_QTABLE_VALUES(k)), visits(HH_QTABLE_STATES)
    {
        assert_true(hh_qtable_init(&t, &c, static_cast<std::uint8_t>(k), q.data(), q.size(), visits.data(),
                                   visits.size()));
        std::uint32_t x = seed;
        for (std::size_t i = 0; i < q.size(); ++i) {
            x = x * 1664525u + 1013904223u;
            q[i] = static_cast<float>(static_cast<std::int32_t>(x)) / 1.0e8f;
        }
        for (std::size_t s = 0; s < visits.size(); s += 3) visits[s] = static_cast<std::uint16_t>(s + seed);
        assert_true(hh_qtable_restore_progress(&t, 0.32f, 600u + seed));
    }
};

PolicyExpectation run_of(const std::string &set, unsigned k)
{
    PolicyExpectation e;
    e.encoding_id = "table5.1";
    e.heuristic_set = set;
    e.heuristics = k;
    return e;
}

const char *kTwo = "exploring,circling";
const char *kThree = "exploring,circling,flocking";

void write_bytes(const std::string &path, const std::vector<std::uint8_t> &b)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(b.data()), static_cast<std::streamsize>(b.size()));
}

}  // namespace

static void test_robot_files_are_named_robot_id_qpol(void **)
{
    assert_string_equal(policy_file_name(3).c_str(), "robot_3.qpol");
    assert_string_equal(policy_file_path("runs/x", 3).c_str(), "runs/x/robot_3.qpol");
    assert_string_equal(policy_file_path("runs/x/", 12).c_str(), "runs/x/robot_12.qpol");
    assert_string_equal(policy_file_path("", 0).c_str(), "robot_0.qpol");
}

static void test_a_written_policy_reads_back_bit_for_bit(void **)
{
    ScratchDir dir;
    const PolicyExpectation run = run_of(kThree, 3);
    Table table(3, 7);
    const std::vector<std::uint8_t> blob = policy_blob(table.t, run);
    const std::string path = policy_file_path(dir.str(), 0);
    write_policy_file(path, blob);
    assert_true(list_dir(dir.str()) == std::vector<std::string>{"robot_0.qpol"});  // no partial left

    const PolicyRead r = read_policy_file(path, run);
    if (!r) fail_msg("%s", r.error.c_str());
    assert_true(r.error.empty());
    assert_int_equal(*r.status, HH_POLICY_OK);
    assert_true(r.policy->blob == blob);
    assert_memory_equal(r.policy->q.data(), table.q.data(), table.q.size() * sizeof(float));
    assert_true(r.policy->visits == table.visits);
    const PolicyHeader &h = r.policy->header;
    assert_string_equal(h.encoding_id.c_str(), "table5.1");
    assert_string_equal(h.heuristic_set.c_str(), kThree);
    assert_int_equal(h.heuristics, 3);
    assert_int_equal(h.state_bits, 13);
    assert_true(h.epsilon == 0.32f);
    assert_int_equal(h.iterations, 607);
    assert_int_equal(h.total_bytes, blob.size());
    assert_int_equal(r.policy->states_visited(), (HH_QTABLE_STATES + 2) / 3);  // every third state
}

static void test_a_truncated_file_is_an_error_naming_it(void **)
{
    ScratchDir dir;
    const PolicyExpectation run = run_of(kThree, 3);
    Table table(3, 1);
    std::vector<std::uint8_t> blob = policy_blob(table.t, run);
    const std::size_t whole = blob.size();
    blob.resize(whole / 2);
    const std::string path = policy_file_path(dir.str(), 4);
    write_bytes(path, blob);
    const PolicyRead r = read_policy_file(path, run);
    assert_false(r.policy.has_value());
    assert_int_equal(*r.status, HH_POLICY_ERR_TRUNCATED);
    const std::string want = "policy " + path + ": truncated: " + std::to_string(whole / 2) + " bytes of the " +
                             std::to_string(whole) + " its header gives";
    assert_string_equal(r.error.c_str(), want.c_str());

    blob.resize(20);
    write_bytes(path, blob);
    const std::string short_want = "policy " + path + ": truncated: 20 bytes, shorter than the 48-byte fixed header";
    assert_string_equal(read_policy_file(path, run).error.c_str(), short_want.c_str());
}

static void test_a_file_of_another_heuristic_set_is_an_error_naming_both_sets(void **)
{
    ScratchDir dir;
    Table table(2, 3);
    const std::string path = dir / "robot_3.qpol";
    write_policy_file(path, policy_blob(table.t, run_of(kTwo, 2)));
    const PolicyRead r = read_policy_file(path, run_of(kThree, 3));
    assert_false(r.policy.has_value());
    assert_int_equal(*r.status, HH_POLICY_ERR_HEURISTIC_SET);
    const std::string want = "policy " + path +
                             ": heuristic set 'exploring,circling' differs from the run's "
                             "'exploring,circling,flocking'";
    assert_string_equal(r.error.c_str(), want.c_str());
}

static void test_a_missing_file_is_an_error_naming_it(void **)
{
    ScratchDir dir;
    const std::string path = policy_file_path(dir.str(), 9);
    const PolicyRead r = read_policy_file(path, run_of(kThree, 3));
    assert_false(r.policy.has_value());
    assert_false(r.status.has_value());
    const std::string want = "policy " + path + ": cannot read: No such file or directory";
    assert_string_equal(r.error.c_str(), want.c_str());
    assert_string_equal(read_policy_file(path).error.c_str(), want.c_str());
}

static void test_other_encodings_parameters_counts_and_corruption_are_named(void **)
{
    ScratchDir dir;
    const std::string path = dir / "robot_1.qpol";
    Table table(3, 5);
    PolicyExpectation other_encoding = run_of(kThree, 3);
    other_encoding.encoding_id = "table5.9";
    write_policy_file(path, policy_blob(table.t, other_encoding));
    std::string want = "policy " + path + ": state encoding 'table5.9' (13 bits) differs from the run's "
                                          "'table5.1' (13 bits)";
    assert_string_equal(read_policy_file(path, run_of(kThree, 3)).error.c_str(), want.c_str());

    hh_qtable_config_t c = hh_qtable_default_config();
    c.gamma = 0.9f;
    Table other_gamma(3, 5, c);
    write_policy_file(path, policy_blob(other_gamma.t, run_of(kThree, 3)));
    want = "policy " + path +
           ": learner parameters (alpha 0.01, gamma 0.9, epsilon decay 0.2 multiplicative every 200 iterations, "
           "floor 0) differ from the run's (alpha 0.01, gamma 0.7, epsilon decay 0.2 multiplicative every 200 "
           "iterations, floor 0)";
    const PolicyRead params = read_policy_file(path, run_of(kThree, 3));
    assert_int_equal(*params.status, HH_POLICY_ERR_PARAMS);
    assert_string_equal(params.error.c_str(), want.c_str());

    write_policy_file(path, policy_blob(table.t, run_of(kThree, 3)));
    want = "policy " + path + ": 3 heuristics, the run has 4";
    assert_string_equal(read_policy_file(path, run_of(kThree, 4)).error.c_str(), want.c_str());

    std::vector<std::uint8_t> blob = policy_blob(table.t, run_of(kThree, 3));
    blob[blob.size() / 2] ^= 0x04u;
    write_bytes(path, blob);
    want = "policy " + path + ": bad CRC: the file is corrupted";
    assert_string_equal(read_policy_file(path, run_of(kThree, 3)).error.c_str(), want.c_str());
    assert_string_equal(read_policy_file(path).error.c_str(), want.c_str());

    blob[blob.size() / 2] ^= 0x04u;
    blob.push_back(0);
    write_bytes(path, blob);
    want = "policy " + path + ": " + std::to_string(blob.size()) + " bytes, 1 after the end its header gives (" +
           std::to_string(blob.size() - 1) + " bytes)";
    assert_string_equal(read_policy_file(path, run_of(kThree, 3)).error.c_str(), want.c_str());

    write_bytes(path, std::vector<std::uint8_t>(100, 0x20));
    want = "policy " + path + ": not a policy file (bad magic)";
    assert_string_equal(read_policy_file(path).error.c_str(), want.c_str());
}

static void test_a_tool_reads_any_valid_policy_without_an_expectation(void **)
{
    ScratchDir dir;
    const std::string path = dir / "robot_2.qpol";
    hh_qtable_config_t c = hh_qtable_default_config();
    c.gamma = 0.9f;
    c.decay = HH_QTABLE_DECAY_SUBTRACTIVE;
    c.epsilon_min = 0.05f;
    Table table(5, 2, c);
    const std::vector<std::uint8_t> blob = policy_blob(table.t, run_of("a,b,c,d,e", 5));
    write_policy_file(path, blob);
    const PolicyRead r = read_policy_file(path);
    if (!r) fail_msg("%s", r.error.c_str());
    assert_true(r.policy->blob == blob);
    assert_int_equal(r.policy->header.heuristics, 5);
    assert_true(r.policy->header.gamma == 0.9f);
    assert_int_equal(r.policy->header.decay, HH_QTABLE_DECAY_SUBTRACTIVE);
    assert_true(r.policy->visits == table.visits);
}

static void test_writing_bytes_that_are_not_a_policy_is_refused_and_writes_nothing(void **)
{
    ScratchDir dir;
    const std::string path = dir / "robot_0.qpol";
    bool threw = false;
    try {
        write_policy_file(path, std::vector<std::uint8_t>(64, 0));
    } catch (const std::invalid_argument &e) {
        threw = true;
        assert_non_null(std::strstr(e.what(), path.c_str()));
    }
    assert_true(threw);
    assert_true(list_dir(dir.str()).empty());
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_robot_files_are_named_robot_id_qpol),
        cmocka_unit_test(test_a_written_policy_reads_back_bit_for_bit),
        cmocka_unit_test(test_a_truncated_file_is_an_error_naming_it),
        cmocka_unit_test(test_a_file_of_another_heuristic_set_is_an_error_naming_both_sets),
        cmocka_unit_test(test_a_missing_file_is_an_error_naming_it),
        cmocka_unit_test(test_other_encodings_parameters_counts_and_corruption_are_named),
        cmocka_unit_test(test_a_tool_reads_any_valid_policy_without_an_expectation),
        cmocka_unit_test(test_writing_bytes_that_are_not_a_policy_is_refused_and_writes_nothing),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

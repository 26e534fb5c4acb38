// Tests of sim_host/output/atomic_file.cpp: a file appears under its name
// only when complete; an abandoned one leaves nothing behind.
#include "output/atomic_file.hpp"

#include "output_support.hpp"

using namespace out_test;
using namespace swarmhh::sim::output;

static void test_a_file_appears_only_on_commit(void **)
{
    ScratchDir dir;
    AtomicFile f(dir.str(), "a.csv");
    f.write("x,y\n");
    std::fflush(f.get());
    assert_false(exists(dir / "a.csv"));
    assert_string_equal(read_file(dir / ".a.csv.partial").c_str(), "x,y\n");
    f.write("1,2\n");
    f.commit();
    assert_string_equal(read_file(dir / "a.csv").c_str(), "x,y\n1,2\n");
    assert_false(exists(dir / ".a.csv.partial"));
    assert_string_equal(f.final_path().c_str(), (dir / "a.csv").c_str());
}

static void test_an_abandoned_file_leaves_nothing_and_keeps_the_old_one(void **)
{
    ScratchDir dir;
    write_file_atomic(dir.str(), "b.txt", "old\n");
    {
        AtomicFile f(dir.str(), "b.txt");
        f.write("half of the new");
    }  // never committed
    assert_string_equal(read_file(dir / "b.txt").c_str(), "old\n");
    assert_int_equal(list_dir(dir.str()).size(), 1);
}

static void test_a_path_another_writer_fills_is_renamed_on_commit(void **)
{
    ScratchDir dir;
    AtomicPath p(dir.str(), "c.bin");
    {
        std::FILE *f = std::fopen(p.temp_path().c_str(), "wb");
        assert_non_null(f);
        std::fputs("data", f);
        std::fclose(f);
    }
    assert_false(exists(p.final_path()));
    p.commit();
    assert_true(p.committed());
    assert_string_equal(read_file(dir / "c.bin").c_str(), "data");
}

static void test_an_unwritable_folder_is_an_error_naming_the_file(void **)
{
    bool threw = false;
    try {
        AtomicFile f("/nonexistent/swarmhh/dir", "d.csv");
    } catch (const std::runtime_error &e) {
        threw = true;
        assert_non_null(std::strstr(e.what(), "/nonexistent/swarmhh/dir/.d.csv.partial"));
    }
    assert_true(threw);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_file_appears_only_on_commit),
        cmocka_unit_test(test_an_abandoned_file_leaves_nothing_and_keeps_the_old_one),
        cmocka_unit_test(test_a_path_another_writer_fills_is_renamed_on_commit),
        cmocka_unit_test(test_an_unwritable_folder_is_an_error_naming_the_file),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

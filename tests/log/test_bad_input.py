"""swarmhh-log refuses every bad input with a message naming the problem and
exit status 2, writing nothing -- not to standard output, and with --out
neither the file nor a partial one -- and exits 1, naming the fix, when this
machine lacks the lcm module or the generated types."""

import os
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT, encode, lcm_event, pose, swarmhh_log, write_log

sys.dont_write_bytecode = True


@pytest.fixture
def good_log(tmp_path):
    """Three poses, a heuristic change and an LED change of robots 1 and 2."""
    return write_log(tmp_path / "good.lcmlog", [
        (0, "SWARMHH_POSE", pose(0, 1)),
        (0, "SWARMHH_POSE", pose(0, 2)),
        (0, "SWARMHH_HEURISTIC", encode("swarmhh.telemetry.robot_heuristic_t", time_ms=0, robot_id=1,
                                        heuristic=2, locked=False)),
        (1000, "SWARMHH_POSE", pose(1000, 1)),
        (1000, "SWARMHH_LED", encode("swarmhh.telemetry.robot_led_t", time_ms=1000, robot_id=2, colour=1)),
    ])


def refused(path, *flags, says, tmp_path=None):
    """Run swarmhh-log on path; assert exit 2, nothing on stdout, `says` in
    the one-line message; with tmp_path, also with --out there: the earlier
    file untouched and no partial file left. Returns the message."""
    p = swarmhh_log(path, *flags)
    assert p.returncode == 2, f"exit {p.returncode}\nstdout:\n{p.stdout}\nstderr:\n{p.stderr}"
    assert p.stdout == ""
    assert says in p.stderr, p.stderr
    if tmp_path is not None:
        out_dir = tmp_path / "out"
        out_dir.mkdir(exist_ok=True)
        out = out_dir / "rows.jsonl"
        out.write_text("an earlier file\n")
        q = swarmhh_log(path, *flags, "--out", out)
        assert q.returncode == 2 and says in q.stderr, q.stderr
        assert out.read_text() == "an earlier file\n"
        assert os.listdir(out_dir) == ["rows.jsonl"]
    return p.stderr


def test_the_fixture_log_itself_is_read(good_log):
    p = swarmhh_log(good_log, "--list")
    assert p.returncode == 0, p.stderr
    assert len(p.stdout.splitlines()) == 1 + 3


def test_a_file_that_is_not_an_lcm_log(tmp_path):
    text = tmp_path / "notes.txt"
    text.write_text("interval,end_s,robot\n0,40,1\n")
    refused(text, says="not an LCM log (it does not start with LCM's event sync word 0xEDA1DA01)",
            tmp_path=tmp_path)


def test_a_file_shorter_than_a_sync_word(tmp_path):
    tiny = tmp_path / "tiny"
    tiny.write_bytes(b"\xed")
    refused(tiny, says="not an LCM log")


def test_an_empty_file(tmp_path):
    empty = tmp_path / "empty.lcmlog"
    empty.write_bytes(b"")
    refused(empty, says="empty file (0 bytes), not an LCM log", tmp_path=tmp_path)


def test_a_missing_file(tmp_path):
    refused(tmp_path / "nothing.lcmlog", says="nothing.lcmlog: no such file", tmp_path=tmp_path)


def test_a_folder(tmp_path):
    refused(tmp_path, says="is a folder, not an LCM log")


def test_a_log_cut_inside_its_last_event(good_log, tmp_path):
    data = good_log.read_bytes()
    cut = tmp_path / "cut.lcmlog"
    cut.write_bytes(data[:-5])
    last = len(data) - len(lcm_event(4, 1000, "SWARMHH_LED", encode(
        "swarmhh.telemetry.robot_led_t", time_ms=1000, robot_id=2, colour=1)))
    refused(cut, says=f"truncated log: it ends inside event 4 at byte {last} ({len(data) - 5 - last} of its "
                      f"{len(data) - last} bytes)", tmp_path=tmp_path)


def test_a_log_cut_inside_an_event_header(good_log, tmp_path):
    data = good_log.read_bytes()
    first = len(lcm_event(0, 0, "SWARMHH_POSE", pose(0, 1)))
    cut = tmp_path / "cut.lcmlog"
    cut.write_bytes(data[:first + 10])
    refused(cut, says=f"truncated log: it ends inside the header of event 1 at byte {first} (10 of 28 bytes)",
            tmp_path=tmp_path)


def test_bytes_between_events(good_log, tmp_path):
    # LCM's own reader skips these silently, to the next sync word.
    data = good_log.read_bytes()
    first = len(lcm_event(0, 0, "SWARMHH_POSE", pose(0, 1)))
    bad = tmp_path / "bad.lcmlog"
    bad.write_bytes(data[:first] + b"stray bytes" + data[first:])
    refused(bad, says=f"corrupt log: the bytes at byte {first}, after event 0, are not an LCM event",
            tmp_path=tmp_path)


def test_an_event_with_an_impossible_channel_length(tmp_path):
    bad = write_log(tmp_path / "bad.lcmlog", [(0, "SWARMHH_POSE", pose(0, 1))])
    data = bytearray(bad.read_bytes())
    data[20:24] = (5000).to_bytes(4, "big")  # the header's channel length
    bad.write_bytes(bytes(data))
    refused(bad, says="event 0 at byte 0 has a channel name of 5000 bytes (LCM allows 1 to 999)")


def test_a_payload_of_no_proto_type(tmp_path):
    bad = write_log(tmp_path / "bad.lcmlog", [(0, "SWARMHH_POSE", pose(0, 1)),
                                              (0, "OTHER", b"\x01\x02\x03\x04\x05\x06\x07\x08rest")])
    first = len(lcm_event(0, 0, "SWARMHH_POSE", pose(0, 1)))
    refused(bad, says=f"event 1 (byte {first}) on OTHER: the payload is no proto/ type (fingerprint "
                      "0x0102030405060708)", tmp_path=tmp_path)


def test_a_payload_cut_short(tmp_path):
    bad = write_log(tmp_path / "bad.lcmlog", [(0, "SWARMHH_POSE", pose(0, 1)[:-3])])
    refused(bad, says="the payload of 27 bytes is too short for swarmhh.telemetry.robot_pose_t", tmp_path=tmp_path)


def test_a_payload_with_bytes_left_over(tmp_path):
    bad = write_log(tmp_path / "bad.lcmlog", [(0, "SWARMHH_POSE", pose(0, 1) + b"\x00\x00")])
    refused(bad, says="2 bytes left over after swarmhh.telemetry.robot_pose_t", tmp_path=tmp_path)


def test_a_radio_message_is_not_telemetry(tmp_path):
    bad = write_log(tmp_path / "bad.lcmlog", [(0, "RADIO", encode("swarmhh.radio.control_t"))])
    refused(bad, says="swarmhh.radio.control_t carries no simulated time (time_ms): not a telemetry message")


def test_a_channel_whose_type_changes(tmp_path):
    bad = write_log(tmp_path / "bad.lcmlog", [
        (0, "SWARMHH_POSE", pose(0, 1)),
        (0, "SWARMHH_POSE", encode("swarmhh.telemetry.robot_led_t", time_ms=0, robot_id=1, colour=1))])
    refused(bad, says="on SWARMHH_POSE is a swarmhh.telemetry.robot_led_t, the channel's earlier ones "
                      "swarmhh.telemetry.robot_pose_t")


def test_a_channel_the_log_does_not_hold(good_log, tmp_path):
    msg = refused(good_log, "--channel", "SWARMHH_POSE,SWARMHH_REWARD", says="--channel SWARMHH_REWARD: no channel",
                  tmp_path=tmp_path)
    assert "its channels: SWARMHH_HEURISTIC, SWARMHH_LED, SWARMHH_POSE" in msg
    refused(good_log, "--channel", "swarmhh_*", says="--channel swarmhh_*: no channel")  # globs are case-sensitive


def test_a_robot_the_log_does_not_hold(good_log, tmp_path):
    msg = refused(good_log, "--robot", "2,7", says="--robot 7: no message of that robot", tmp_path=tmp_path)
    assert "its robots: 1, 2" in msg


def test_csv_of_several_types(good_log, tmp_path):
    refused(good_log, "--format", "csv", "--channel", "SWARMHH_POSE,SWARMHH_LED",
            says="--format csv holds one message type's columns", tmp_path=tmp_path)


@pytest.mark.parametrize("flags, says", [
    (["--bogus"], "unrecognized arguments: --bogus"),
    (["--format", "xml"], "argument --format: invalid choice: 'xml'"),
    (["--from", "abc"], "--from 'abc': not a number of seconds"),
    (["--to", "nan"], "--to 'nan': not a finite number of seconds"),
    (["--from", "5", "--to", "4"], "--from 5 is after --to 4"),
    (["--robot", "one"], "--robot 'one': not a robot id"),
    (["--robot", "70000"], "--robot 70000: out of range 0..65535"),
    (["--robot", "1,"], "--robot '': not a robot id"),
    (["--channel", ""], "--channel '': an empty channel name"),
    (["--from"], "argument --from: expected one argument"),
], ids=lambda v: " ".join(v) if isinstance(v, list) else None)
def test_a_wrong_flag_or_value(good_log, flags, says, tmp_path):
    refused(good_log, *flags, says=says, tmp_path=tmp_path if flags != ["--from"] else None)


def test_no_log_named(tmp_path):
    p = swarmhh_log()
    assert p.returncode == 2 and p.stdout == ""
    assert "the following arguments are required: log" in p.stderr


def test_out_in_a_missing_folder(good_log, tmp_path):
    refused(good_log, "--out", tmp_path / "no" / "rows.jsonl", says=f"the folder {tmp_path / 'no'} does not exist")


def test_out_naming_a_folder(good_log, tmp_path):
    refused(good_log, "--out", tmp_path, says="is a folder; name a file")


def test_out_naming_the_log_itself(good_log):
    before = good_log.read_bytes()
    refused(good_log, "--out", good_log, says="is the log being read")
    assert good_log.read_bytes() == before


def test_missing_generated_types_exit_1_and_say_how_to_build_them(good_log, tmp_path):
    p = swarmhh_log(good_log, "--types", tmp_path)
    assert p.returncode == 1 and p.stdout == ""
    assert "no generated Python types" in p.stderr and "--target swarmhh_lcm_python" in p.stderr


def test_missing_lcm_module_exits_1_and_names_install_deps(good_log, tmp_path):
    # A copy of the tool with no .venv beside it, run by Debian's python3.
    probe = subprocess.run(["/usr/bin/python3", "-c", "import lcm"], capture_output=True)
    if probe.returncode == 0:
        pytest.skip("Debian's python3 has an lcm module here")
    tools = tmp_path / "copy" / "tools"
    shutil.copytree(ROOT / "tools" / "log", tools / "log", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy2(ROOT / "tools" / "swarmhh-log", tools / "swarmhh-log")
    p = subprocess.run([str(tools / "swarmhh-log"), str(good_log), "--types", os.environ.get(
        "SWARMHH_LCM_TYPES", str(ROOT / "build" / "release" / "python"))], capture_output=True, text=True)
    assert p.returncode == 1 and p.stdout == ""
    assert "the lcm Python module is missing: run tools/install_deps.sh" in p.stderr

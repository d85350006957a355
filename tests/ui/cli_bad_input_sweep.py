#!/usr/bin/env python3
"""The bad-input sweep: every subcommand over a table of bad inputs, bad numbers and bad outputs.

Each case runs `flexnav` with one thing wrong and everything else good, and must end with a
non-zero exit, no signal, no time-out, exactly one line on stderr in FlexNav's words (no library
text), every output that existed before byte-identical, and no file left behind. Prints a table
per subcommand and exits non-zero on any failure.
Usage: cli_bad_input_sweep.py FLEXNAV SOURCE_DIR [--list | --errors FILE (every case's stderr)]
"""
import collections
import concurrent.futures
import glob
import json
import os
import random
import shutil
import struct
import subprocess
import sys
import tempfile

FLEXNAV, SOURCE = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
WORK = tempfile.mkdtemp(prefix="flexnav_sweep_")
GOOD = os.path.join(WORK, "good")
BAD = os.path.join(WORK, "bad")
CASE_TIMEOUT_S = 60
PRE_EXISTING = b"an output that existed before the run\n"
LIBRARY_TEXT = ("json.exception", "terminate called", "what():", "libpng", "OpenCV(", "Assertion", "std::",
                "basic_string", "vector::", "stoi", "stod", "Segmentation", "Aborted", "core dumped")


def flexnav(*args, cwd=None):
    result = subprocess.run([FLEXNAV, *args], capture_output=True, timeout=600, cwd=cwd)
    if result.returncode != 0:
        sys.exit(f"set-up failed: flexnav {' '.join(args)}: {result.stderr.decode(errors='replace')}")


def write(path, data):
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    return path


def good(name):
    return os.path.join(GOOD, name)


def set_up_good_inputs():
    os.makedirs(GOOD)
    flexnav("simulate", "--seconds", "12", "--seed", "3", "--out", good("ins"))
    flexnav("simulate", "--scenario", "calibration", "--seconds", "40", "--rate", "50", "--seed", "3", "--out", good("cal"))
    flexnav("calibrate", "--chain", "--input", good("cal/imu.csv"), "--out", good("chain.json"))
    shutil.copy(os.path.join(SOURCE, "resources/calibration/ck_acc_log.csv"), good("triads.csv"))
    flexnav("calibrate", "--input", good("triads.csv"), "--all-samples", "--out", good("accel.json"))
    shutil.copy(os.path.join(SOURCE, "resources/recordings/virtual_colonoscope_1.5s.fnrec"), good("rec.fnrec"))
    shutil.copy(os.path.join(SOURCE, "resources/anatomy/EdinGCA_3D_00090/large_intestine_path.json"), good("path.json"))
    with open(os.path.join(SOURCE, "tests/data/broad/01_undisturbed_slow_rotation_A.csv")) as f:
        write(good("broad.csv"), "".join(f.readlines()[:3000]))
    points = {"A": (0, 0, 0), "B": (100, 0, 0), "C": (0, 80, 0), "D": (0, 0, 60), "E": (50, 50, 50)}
    write(good("moving.csv"), "label,x,y,z\n" + "".join(f"{k},{x},{y},{z}\n" for k, (x, y, z) in points.items()))
    write(good("fixed.csv"), "label,x,y,z\n" + "".join(f"{k},{x + 10},{y - 5},{z + 2}\n" for k, (x, y, z) in points.items()))
    write(good("targets.csv"), "label,x,y,z\nT,20,20,20\n")
    flexnav("register", "--fixed", good("fixed.csv"), "--moving", good("moving.csv"), "--out", good("T.json"))
    write(good("stylus.txt"), "A,1,2,3\nB,4,5,6\nC,7,8,9\n")
    flexnav("simulate-stereo", "--scene", "chessboard", "--pairs", "4", "--out", good("board"))
    flexnav("stereo-calibrate", "--left", good("board/left_*.png"), "--right", good("board/right_*.png"),
            "--board", "9x6", "--square-mm", "30", "--out", good("stereo.json"))
    flexnav("simulate-stereo", "--scene", "blobs", "--out", good("blobs"))
    shutil.copy(os.path.join(SOURCE, "resources/anatomy/EdinGCA_3D_00090/large_intestine_20k.stl"), good("mesh.stl"))
    flexnav("replay", good("rec.fnrec"), "--export-mha", good("poses.seq.mha"))


def recording_variants(rec):
    """Recordings that cannot be opened at all (a damaged body is reported, not refused)."""
    json_length = struct.unpack_from("<I", rec, 12)[0]
    bad_version = bytearray(rec)
    bad_version[8] = 9
    bad_crc = bytearray(rec)
    bad_crc[20] ^= 1
    huge_length = bytearray(rec)
    struct.pack_into("<I", huge_length, 12, 0xFFFFFFF0)
    no_sensors = bytearray(rec[:16])
    header = b'{"device":"x","started_utc":"","sensors":"many"}'
    struct.pack_into("<I", no_sensors, 12, len(header))
    no_sensors += header
    no_sensors += struct.pack("<I", zlib_crc32(bytes(no_sensors)))
    return {"rec_bad_magic": b"FLEXNREX" + rec[8:], "rec_cut_header": rec[:10], "rec_cut_json": rec[:16 + json_length // 2],
            "rec_bad_version": bytes(bad_version), "rec_header_crc": bytes(bad_crc), "rec_huge_json_length": bytes(huge_length),
            "rec_header_types": bytes(no_sensors)}


def zlib_crc32(data):
    import zlib
    return zlib.crc32(data) & 0xFFFFFFFF


def samples_as(imu, value):
    """The chain's rows with every sample field (all but t and sensor) set to `value`."""
    rows = [",".join(r.split(",")[:2] + [value] * (len(r.split(",")) - 2)) for r in imu[1:60]]
    return imu[0] + "\n" + "\n".join(rows) + "\n"


def deep_json(depth):
    return "[" * depth + "]" * depth


def set_up_bad_inputs():
    """Bad files by kind: 'any' apply to every input, the others to inputs of their kind."""
    os.makedirs(BAD)
    rng = random.Random(7)
    os.makedirs(os.path.join(BAD, "a_directory"))
    os.symlink("loop_b", os.path.join(BAD, "loop_a"))
    os.symlink("loop_a", os.path.join(BAD, "loop_b"))
    imu = open(good("ins/imu.csv")).read().splitlines()
    header = imu[0]
    any_kind = {
        "missing": os.path.join(BAD, "no_such_file"),
        "directory": os.path.join(BAD, "a_directory"),
        "dev_null": "/dev/null",
        "symlink_loop": os.path.join(BAD, "loop_a"),
        "empty": write(os.path.join(BAD, "empty"), b""),
        "random_bytes": write(os.path.join(BAD, "random.bin"), bytes(rng.randrange(256) for _ in range(4096))),
        "zeros": write(os.path.join(BAD, "zeros.bin"), bytes(4096)),
        "one_word": write(os.path.join(BAD, "word.txt"), "hello\n"),
        "long_line": write(os.path.join(BAD, "long_line.txt"), "x" * (1 << 20)),
        "nul_in_text": write(os.path.join(BAD, "nul.txt"), header + "\n1,0\0,2\n"),
        "utf16": write(os.path.join(BAD, "utf16.txt"), header.encode("utf-16")),
    }
    csv = {
        "csv_header_only": header + "\n",
        "csv_comment_only": "# nothing but a comment\n",
        "csv_wrong_columns": "a,b,c\n1,2,3\n",
        "csv_empty_column_names": ",,,\n1,2,3,4\n",
        "csv_nan": header + "\n" + "\n".join(",".join("nan" for _ in header.split(",")) for _ in range(5)) + "\n",
        "csv_inf": samples_as(imu, "inf"),
        "csv_1e308": samples_as(imu, "1e308"),
        "csv_1e400": samples_as(imu, "1e400"),
        "csv_words": header + "\n" + "\n".join(",".join("word" for _ in header.split(",")) for _ in range(5)) + "\n",
        "csv_hex": header + "\n" + "\n".join(",".join("0x1p3" for _ in header.split(",")) for _ in range(5)) + "\n",
        "csv_short_rows": header + "\n" + "\n".join(imu[i].rsplit(",", 3)[0] for i in range(1, 60)) + "\n",
        "csv_empty_fields": header + "\n" + "\n".join("," * (len(header.split(",")) - 1) for _ in range(5)) + "\n",
        "csv_sensor_1e30": header + "\n" + "\n".join("0.1,1e30," + ",".join(imu[i].split(",")[2:]) for i in range(1, 60)) + "\n",
        "csv_sensor_negative": header + "\n" + "\n".join("0.1,-1," + ",".join(imu[i].split(",")[2:]) for i in range(1, 60)) + "\n",
        "csv_sensor_fraction": header + "\n" + "\n".join("0.1,2.5," + ",".join(imu[i].split(",")[2:]) for i in range(1, 60)) + "\n",
        "csv_time_backwards": header + "\n" + "\n".join(f"{100 - i},0," + ",".join(imu[i].split(",")[2:]) for i in range(1, 60)) + "\n",
        "csv_one_row": header + "\n" + imu[1] + "\n",
        "csv_cut_mid_row": "\n".join(imu[:80]) + "\n" + imu[80][: len(imu[80]) // 2],
    }
    json_kind = {
        "json_object_empty": "{}", "json_array_empty": "[]", "json_other_object": '{"a": 1}', "json_null": "null",
        "json_string": '"text"', "json_number": "42", "json_cut": '{"name": "x", "sensors": [', "json_deep": deep_json(100000),
        "json_nan_word": '{"matrix": NaN}', "json_huge_number": '{"matrix": [[1e400]]}', "json_wrong_types": '{"sensors": "many", "points": {"x": 1}, "matrix": "I", "length_mm": "long"}',
        "json_trailing": '{"a": 1} {"b": 2}', "json_bom_garbage": "\ufeff{garbage",
    }
    fiducials = {
        "fid_duplicate_labels": "label,x,y,z\nA,1,2,3\nA,4,5,6\nB,7,8,9\nC,1,1,1\n",
        "fid_nan": "label,x,y,z\nA,nan,2,3\nB,4,5,6\nC,7,8,9\nD,1,0,1\n",
        "fid_inf": "label,x,y,z\nA,inf,2,3\nB,4,5,6\nC,7,8,9\nD,1,0,1\n",
        "fid_huge": "label,x,y,z\nA,1e300,2,3\nB,4,5,6\nC,7,8,9\nD,1,0,1\n",
        "fid_words": "label,x,y,z\nA,one,2,3\n",
        "fid_no_label": "label,x,y,z\n,1,2,3\nB,4,5,6\nC,7,8,9\n",
        "fid_missing_column": "label,x,y\nA,1,2\n",
        "fid_header_only": "label,x,y,z\n",
        "fid_collinear": "label,x,y,z\nA,0,0,0\nB,1,0,0\nC,2,0,0\nD,3,0,0\nE,4,0,0\n",
        "fid_no_common_labels": "label,x,y,z\nP,0,0,0\nQ,100,0,0\nR,0,80,0\nS,0,0,60\n",
    }
    png_bytes = open(good("board/left_00.png"), "rb").read()
    images = {"png_cut": png_bytes[: len(png_bytes) // 2], "png_header_only": png_bytes[:33], "png_text": b"not a picture\n",
              "png_flipped": png_bytes[:200] + bytes(b ^ 0x55 for b in png_bytes[200:400]) + png_bytes[400:]}
    stl = open(good("mesh.stl"), "rb").read()
    meshes = {
        "mesh_ply_billion": "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nend_header\n",
        "mesh_stl_cut": stl[: len(stl) // 3],
        "mesh_obj_nan": "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
        "mesh_obj_no_faces": "v 0 0 0\nv 1 0 0\nv 0 1 0\n",
        "mesh_obj_bad_index": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n",
        "mesh_stl_huge_count": stl[:80] + struct.pack("<I", 0x7FFFFFFF) + stl[84:200],
    }
    rec = open(good("rec.fnrec"), "rb").read()
    kinds = {"any": any_kind}
    for kind, table, suffix in (("csv", csv, ".csv"), ("json", json_kind, ".json"), ("fid", fiducials, ".csv"),
                                ("png", images, ".png"), ("mesh", None, None), ("rec", recording_variants(rec), ".fnrec")):
        if kind == "mesh":
            kinds[kind] = {name: write(os.path.join(BAD, name + (".ply" if "ply" in name else ".obj" if "obj" in name else ".stl")), data)
                           for name, data in meshes.items()}
        else:
            kinds[kind] = {name: write(os.path.join(BAD, name + suffix), data) for name, data in table.items()}
    # A file of another kind where one kind is expected.
    kinds["csv"]["csv_is_a_recording"] = good("rec.fnrec")
    kinds["json"]["json_is_a_csv"] = good("triads.csv")
    kinds["fid"]["fid_is_json"] = write(os.path.join(BAD, "fid_as.mrk.json"), '{"markups": [{"controlPoints": [{"position": [1, 2]}]}]}')
    kinds["fid"]["fid_fcsv_short"] = write(os.path.join(BAD, "fid_short.fcsv"), "# Markups fiducial file version = 4.11\n1,2,3\n")
    kinds["fid"]["fid_unknown_extension"] = write(os.path.join(BAD, "points.txt"), "label,x,y,z\nA,1,2,3\n")
    kinds["rec"]["rec_is_a_csv"] = good("triads.csv")
    # Instruments whose shapes or simulation are over the memory bound (core/common/memory_bound.h).
    instrument = json.load(open(good("ins/instrument.json")))
    kinds["instrument"] = dict(kinds["json"])
    kinds["instrument"]["instrument_1e9_mm"] = write(os.path.join(BAD, "instrument_1e9_mm.json"),
                                                     json.dumps({**instrument, "length_mm": 1e9}))
    many = [{"id": i, "arc_mm": 0.01 * i} for i in range(100000)]
    kinds["instrument"]["instrument_100k_sensors"] = write(os.path.join(BAD, "instrument_100k_sensors.json"),
                                                           json.dumps({**instrument, "length_mm": 1500, "sensors": many}))
    kinds["png"]["png_is_a_recording"] = good("rec.fnrec")
    return kinds


BAD_NUMBERS = ["nan", "inf", "-inf", "-1", "0", "1e308", "-1e308", "1e400", "abc", "", "1,5", "2x"]
# Values in BAD_NUMBERS that are good for an option (any seed is a seed; angles may be 0 or negative).
GOOD_NUMBERS = {"--seed": {"0", "-1"}, "--dip-deg": {"0", "-1"}, "--entry-pitch-deg": {"0", "-1"}, "--bend-further": {"0"},
                "--cradle-s": {"0"}, "--look-ahead-s": {"0"}, "--count": {"0"}, "--spacing-mm": {"0"},
                "--port": {"0"}, "--max-rate-hz": {"0"}, "--serve-base": {"0"},
                "--loop-bulge-mm": {"0"}}
# Bad inputs that an option rightly accepts: --gyro reads only the rate columns; targets need no
# common labels and may lie on a line.
ACCEPTED = {"calibrate_gyro --input": {"csv_sensor_1e30", "csv_sensor_negative", "csv_sensor_fraction", "csv_time_backwards"},
            "register --targets": {"fid_collinear", "fid_no_common_labels"}}

# Bad output paths: {IN} is replaced by one of the case's input files.
BAD_OUTPUTS = {
    "out_is_input": "{IN}",
    "out_in_missing_folder": "{WORK}/no_such_folder/out.{EXT}",
    "out_under_a_file": "{WORK}/pre_existing.{EXT}/out.{EXT}",
    "out_is_a_directory": "{WORK}/a_folder",
    "out_in_proc": "/proc/flexnav_out.{EXT}",
    "out_empty_name": "",
}


def commands():
    """Per subcommand: its good arguments, which of them are inputs (by kind), numbers, outputs."""
    ins, cal = good("ins"), good("cal")
    return {
        "simulate": dict(args=["simulate", "--seconds", "12", "--seed", "1", "--rate", "50", "--out", "OUT:dir"],
                         numbers=["--seconds", "--rate", "--seed", "--min-bend-radius-mm", "--field-uT", "--dip-deg",
                                  "--truth-every-ms", "--bend-further", "--entry-pitch-deg", "--sensors"],
                         inputs={"--instrument": "instrument", "--path": "json"},
                         bad={"4 kHz for an hour (over the memory bound)": ["--rate", "4000", "--seconds", "3600"]}),
        "simulate_loop": dict(args=["simulate", "--seconds", "12", "--seed", "1", "--rate", "50", "--twist", "none",
                                    "--loop-bulge-mm", "30", "--out", "OUT:dir"],
                              numbers=["--loop-bulge-mm"],
                              bad={"stretch beyond the path": ["--loop-stretch-mm", "200", "99999"],
                                   "stretch reversed": ["--loop-stretch-mm", "420", "200"],
                                   "stretch of one value": ["--loop-stretch-mm", "200"],
                                   "stretch nan": ["--loop-stretch-mm", "nan", "300"],
                                   "times out of order": ["--loop-times-s", "8", "5", "10"],
                                   "times beyond the run": ["--loop-times-s", "4", "6", "30"],
                                   "times of two values": ["--loop-times-s", "4", "6"],
                                   "times inf": ["--loop-times-s", "4", "inf", "8"],
                                   "bulge wider than its stretch": ["--loop-bulge-mm", "400"],
                                   "with --bend-further": ["--bend-further", "0.3"],
                                   "with the cradle scenario": ["--scenario", "cradle"]}),
        "simulate_stream": dict(args=["simulate", "--stream", "pty", "--motion", "scenario", "--seconds", "2", "--speed", "100",
                                      "--wait-reader", "0", "--serve-base", "0", "--out", "OUT:dir"],
                                numbers=["--speed", "--base-rate", "--serve-base"]),
        "calibrate": dict(args=["calibrate", "--input", "IN:csv:" + good("triads.csv"), "--all-samples", "--out", "OUT:json"],
                          numbers=["--reference-norm", "--full-scale", "--still-window"],
                          inputs={"--accel-calibration": "json"}),
        "calibrate_chain": dict(args=["calibrate", "--chain", "--input", "IN:csv:" + good("cal/imu.csv"), "--out", "OUT:json"],
                                numbers=["--gravity"]),
        "calibrate_gyro": dict(args=["calibrate", "--gyro", "--input", "IN:csv:" + good("cal/imu.csv"), "--out", "OUT:json"],
                               numbers=["--still-window"]),
        "orient": dict(args=["orient", "--input", "IN:csv:" + good("broad.csv"), "--method", "ahrs", "--out", "OUT:csv",
                                 "--summary-out", "OUT:json"]),
        "trajectory": dict(args=["trajectory", "--input", "IN:csv:" + good("broad.csv"), "--out", "OUT:csv"],
                           numbers=["--still-s"]),
        "eval-orientation": dict(args=["eval-orientation", "--estimate", "IN:csv:" + good("broad.csv"),
                                       "--reference", "IN:csv:" + good("broad.csv")]),
        "shape": dict(args=["shape", "--instrument", "IN:instrument:" + good("ins/instrument.json"), "--imu", "IN:csv:" + good("ins/imu.csv"),
                            "--base", "IN:csv:" + good("ins/base.csv"), "--calibration", "IN:json:" + good("chain.json"),
                            "--every-ms", "1000", "--out", "OUT:csv", "--sensors-out", "OUT:csv", "--loops-out", "OUT:json",
                            "--summary-out", "OUT:json"],
                      numbers=["--every-ms", "--step-mm", "--cradle-s", "--look-ahead-s"],
                      inputs={"--truth": "csv"}),
        "register": dict(args=["register", "--fixed", "IN:fid:" + good("fixed.csv"), "--moving", "IN:fid:" + good("moving.csv"),
                               "--fle-mm", "0.3", "--out", "OUT:json"],
                         numbers=["--fle-mm"], inputs={"--targets": "fid"}),
        "frames": dict(args=["frames", "--set", "InstrumentToTracker=IN:json:" + good("T.json"), "--get", "TrackerToInstrument",
                             "--out", "OUT:json"]),
        # No tracker listens at --base-igtl: the base is tried for in the background, the recording made.
        "record": dict(args=["record", "--device", "replay:" + good("rec.fnrec") + "?speed=0", "--seconds", "5", "--out", "OUT:fnrec",
                             "--base-igtl", "127.0.0.1:9:BaseToTracker"],
                       numbers=["--seconds"], inputs={"--instrument": "instrument", "--calibration": "json"}),
        "record_device": dict(args=["record", "--device", "IN:rec:" + good("rec.fnrec"), "--seconds", "2", "--out", "OUT:fnrec"]),
        "info": dict(args=["info", "IN:rec:" + good("rec.fnrec")]),
        "replay": dict(args=["replay", "IN:rec:" + good("rec.fnrec"), "--export-csv", "OUT:csv"]),
        "replay_mha": dict(args=["replay", "IN:rec:" + good("rec.fnrec"), "--export-mha", "OUT:mha"],
                           numbers=["--every-ms", "--cradle-s"]),
        "plan": dict(args=["plan", "IN:json:" + good("path.json"), "--out", "OUT:json"], numbers=["--spacing-mm"]),
        "import-mha": dict(args=["import-mha", "IN:any:" + good("poses.seq.mha"), "--transform", "BaseToTracker",
                                 "--out", "OUT:csv"]),
        "serve-igtl": dict(args=["serve-igtl", "--recording", "IN:rec:" + good("rec.fnrec"), "--speed", "100", "--port", "0",
                                 "--bind", "127.0.0.1"],
                           numbers=["--speed", "--port", "--max-rate-hz", "--cradle-s"],
                           inputs={"--calibration": "json", "--instrument": "instrument"}),
        "mesh-info": dict(args=["mesh-info", "IN:mesh:" + good("mesh.stl")]),
        "digitize": dict(args=["digitize", "--device", "IN:any:" + good("stylus.txt"), "--out", "OUT:csv"],
                         numbers=["--count", "--timeout-s"]),
        "stereo-calibrate": dict(args=["stereo-calibrate", "--left", "IN:png:" + good("board/left_*.png"),
                                       "--right", good("board/right_*.png"), "--board", "9x6", "--square-mm", "30", "--out", "OUT:json"],
                                 numbers=["--square-mm", "--marker-mm"],
                                 pairs={"--left": {"--right": good("board/right_00.png")}}),  # one bad pair
        "triangulate": dict(args=["triangulate", "--stereo", "IN:json:" + good("stereo.json"), "--left", "IN:png:" + good("blobs/left_00.png"),
                                  "--right", good("blobs/right_00.png"), "--markers", "blobs", "--out", "OUT:csv"]),
        "simulate-stereo": dict(args=["simulate-stereo", "--scene", "blobs", "--out", "OUT:dir"], numbers=["--pairs", "--seed"]),
        "demo": dict(args=["demo", "--out", "OUT:dir", "--frames", "2"], numbers=["--frames", "--width", "--height"],
                     bad={"bends the path, not the colon": ["--bend-further", "0.3"],
                          "turns the path, not the colon": ["--entry-pitch-deg", "-60"],
                          "not an insertion": ["--scenario", "cradle"]}),
    }


# Options whose bad text a subcommand refuses as a word, with the values to try.
BAD_WORDS = {
    "--method": ["nonsense", "", "AHRS "], "--mode": ["warp"], "--board": ["9x", "x6", "9x6x2", "1x6", "100000x100000", "-9x6"],
    "--scene": ["teapot"], "--model": ["cubic"], "--sensor": ["thermometer"], "--columns": [",,", "ax,,az", "ax,ay", "nope,ay,az"],
    "--set": ["Nonsense", "=x", "AToB=", "AToA=" + os.path.join(GOOD, "T.json")], "--get": ["", "Nothing"],
    "--device": ["", "tcp://127.0.0.1:1", "tcp://999.0.0.1:5", "replay:", "replay:/no/such.fnrec", "/dev/null",
                 "replay:" + os.path.join(GOOD, "rec.fnrec") + "?speed=abc"],
    "--base-igtl": ["", "host", "host:1", "host:0:Base", "host:65536:Base", ":1:Base", "host:1:", "host:1:" + "B" * 21],
    "--bind": ["", "localhost", "256.0.0.1", "::1"],
    "--twist": ["sideways"], "--motion": ["sway", ""], "--noise": ["loud"], "--scenario": ["flight"],
}


def cases():
    table = []
    kinds = set_up_bad_inputs()
    for command, spec in commands().items():
        args = spec["args"]
        input_slots = [i for i, a in enumerate(args) if "IN:" in a]
        for slot in input_slots:
            prefix, kind, good_path = parse_input(args[slot])
            for name, path in {**kinds["any"], **kinds.get(kind, {})}.items():
                if name not in ACCEPTED.get(f"{command} {args[slot - 1]}", ()):
                    case = substitute(args, slot, prefix + path)
                    for option, value in spec.get("pairs", {}).get(args[slot - 1], {}).items():
                        case = substitute(case, case.index(option) + 1, value)
                    table.append((command, f"{args[slot - 1] if slot else 'arg'} {name}", case))
        for option, kind in spec.get("inputs", {}).items():
            for name, path in {**kinds["any"], **kinds.get(kind, {})}.items():
                if name not in ACCEPTED.get(f"{command} {option}", ()):
                    table.append((command, f"{option} {name}", args + [option, path]))
        for option in spec.get("numbers", []):
            for value in (v for v in BAD_NUMBERS if v not in GOOD_NUMBERS.get(option, ())):
                if option in args:
                    table.append((command, f"{option} '{value}'", substitute(args, args.index(option) + 1, value)))
                else:
                    table.append((command, f"{option} '{value}'", args + [option, value]))
        for name, extra in spec.get("bad", {}).items():
            table.append((command, name, args + extra))
        for option, values in BAD_WORDS.items():
            if option in args:
                for value in values:
                    table.append((command, f"{option} '{value}'", substitute(args, args.index(option) + 1, value)))
        output_slots = [i for i, a in enumerate(args) if a.startswith("OUT:")]
        for slot in output_slots:
            for name, template in BAD_OUTPUTS.items():
                if name == "out_is_input" and not input_slots:
                    continue
                if args[slot] == "OUT:dir" and name in ("out_in_missing_folder", "out_is_a_directory"):
                    continue  # an output folder is made, or written into
                table.append((command, f"{args[slot - 1]} {name}", ("BAD_OUT", slot, template)))
        table.append((command, "unknown option", args + ["--no-such-option"]))
        table.append((command, "stray argument", args + ["stray"]))
    return table


def parse_input(arg):
    prefix, rest = arg.split("IN:", 1)
    kind, path = rest.split(":", 1)
    return prefix, kind, path


def substitute(args, slot, value):
    out = list(args)
    out[slot] = value
    return out


def resolve(command, args, case_dir):
    """Concrete arguments: outputs in the case's folder, pre-existing; inputs to their paths."""
    spec_args = commands()[command]["args"]
    bad_out = None
    if args and args[0] == "BAD_OUT":
        bad_out = args
        args = list(spec_args)
    concrete, outputs = [], []
    for i, a in enumerate(args):
        if bad_out and i == bad_out[1]:
            ext = a.split(":", 1)[1]
            first_input = next((parse_input(x)[2] for x in spec_args if "IN:" in x), "")
            first_input = sorted(glob.glob(first_input))[0] if "*" in first_input else first_input
            value = bad_out[2].format(IN=first_input, WORK=case_dir, EXT=ext)
            concrete.append(value)
            continue
        if a.startswith("OUT:"):
            ext = a.split(":", 1)[1]
            path = os.path.join(case_dir, f"out{i}.{ext}")
            if ext != "dir":
                write(path, PRE_EXISTING)
                outputs.append(path)
            concrete.append(path)
        elif "IN:" in a:
            prefix, _, path = parse_input(a)
            concrete.append(prefix + path)
        else:
            concrete.append(a)
    write(os.path.join(case_dir, "pre_existing." + "csv"), PRE_EXISTING)
    for ext in ("json", "fnrec", "dir"):
        write(os.path.join(case_dir, f"pre_existing.{ext}"), PRE_EXISTING)
    os.makedirs(os.path.join(case_dir, "a_folder"), exist_ok=True)
    return concrete, outputs


def run_case(index, command, name, args):
    case_dir = os.path.join(WORK, f"case_{index:04d}")
    os.makedirs(case_dir)
    concrete, outputs = resolve(command, args, case_dir)
    before = sorted(os.listdir(case_dir))
    problems = []
    try:
        result = subprocess.run([FLEXNAV, *concrete], capture_output=True, timeout=CASE_TIMEOUT_S, cwd=case_dir,
                                stdin=subprocess.DEVNULL)
        rc, err = result.returncode, result.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired:
        return command, name, [("hangs", f"over {CASE_TIMEOUT_S} s")], ""
    if rc < 0:
        problems.append(("crashes", f"signal {-rc}"))
    elif rc == 0:
        problems.append(("exit 0", "exit 0"))
    lines = err.splitlines()
    if len(lines) != 1:
        problems.append(("not one line", f"{len(lines)} stderr lines"))
    if any(t in err for t in LIBRARY_TEXT):
        problems.append(("library text", "library text"))
    for path in outputs + [os.path.join(case_dir, "pre_existing." + e) for e in ("csv", "json", "fnrec", "dir")]:
        if not os.path.isfile(path) or open(path, "rb").read() != PRE_EXISTING:
            problems.append(("changed files", "changed " + os.path.basename(path)))
    after = sorted(os.listdir(case_dir))
    if after != before:
        problems.append(("left files", "left " + ",".join(sorted(set(after) - set(before)))))
    shutil.rmtree(case_dir, ignore_errors=True)
    return command, name, problems, err.strip().replace("\n", " | ")[:200]


def fingerprint(folder):
    prints = {}
    for root, _, files in os.walk(folder):
        for f in files:
            path = os.path.join(root, f)
            if os.path.isfile(path) and not os.path.islink(path):
                with open(path, "rb") as handle:
                    prints[path] = hash(handle.read())
    return prints


def main():
    set_up_good_inputs()
    table = cases()
    inputs_before = fingerprint(GOOD)
    if "--only" in sys.argv:  # --only CMD[,CMD...]: a subset, while working on those commands
        wanted = set(sys.argv[sys.argv.index("--only") + 1].split(","))
        table = [case for case in table if case[0] in wanted]
    if "--list" in sys.argv:
        for command, name, args in table:
            print(command, "|", name)
        return 0
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as pool:
        futures = [pool.submit(run_case, i, *case) for i, case in enumerate(table)]
        for future in concurrent.futures.as_completed(futures):
            results.append(future.result())
    inputs_changed = [p for p, h in fingerprint(GOOD).items() if inputs_before.get(p) != h]
    columns = ["cases", "crashes", "hangs", "exit 0", "not one line", "library text", "changed files", "left files"]
    per_command = collections.OrderedDict()
    failures = 0
    for command, name, problems, err in sorted(results, key=lambda r: (r[0], r[1])):
        row = per_command.setdefault(command, collections.Counter())
        row["cases"] += 1
        for category in {c for c, _ in problems}:
            row[category] += 1
        if problems:
            failures += 1
            print(f"FAIL {command} {name}: {', '.join(d for _, d in problems)}: {err}")
    print("\n| subcommand | " + " | ".join(columns) + " |")
    print("|---" * (len(columns) + 1) + "|")
    total = collections.Counter()
    for command, row in per_command.items():
        total.update(row)
        print(f"| {command} | " + " | ".join(str(row[c]) for c in columns) + " |")
    print("| all | " + " | ".join(str(total[c]) for c in columns) + " |")
    if inputs_changed:
        print("inputs changed:", inputs_changed)
        failures += 1
    if "--errors" in sys.argv:
        with open(sys.argv[sys.argv.index("--errors") + 1], "w") as f:
            for command, name, problems, err in sorted(results, key=lambda r: (r[0], r[1])):
                f.write(f"{command} | {name} | {err}\n")
    shutil.rmtree(WORK, ignore_errors=True)
    print(f"\n{len(results)} bad-input cases, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

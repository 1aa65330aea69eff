#!/usr/bin/env bash
# End-to-end tests of the holes3d command line: bad inputs and parameters must exit with code 2
# and one clear message; good inputs in every format must agree.
#   run_cli_tests.sh HOLES3D_BINARY [DATA_DIR]
set -u
bin=$1
data_dir=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0

pass() { echo "PASS $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1: $2"; failed=$((failed + 1)); }

# run ARGS...: runs the binary, leaves rc, $tmp/out, $tmp/err.
run() {
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
}

# expect_error NAME PATTERN ARGS...: exit code 2, nothing on stdout, one stderr line that starts
# with "holes3d: error: " and matches the extended regular expression PATTERN.
expect_error() {
  local name=$1 pattern=$2
  shift 2
  run "$@"
  local err
  err=$(head -c 600 "$tmp/err")
  if [ "$rc" -ne 2 ]; then
    fail "$name" "exit code $rc, expected 2; stderr: $err"
  elif [ -s "$tmp/out" ]; then
    fail "$name" "stdout is not empty: $(head -c 200 "$tmp/out")"
  elif [ "$(wc -l <"$tmp/err")" -ne 1 ]; then
    fail "$name" "expected one stderr line, got: $err"
  elif ! grep -q '^holes3d: error: ' "$tmp/err"; then
    fail "$name" "message does not start with 'holes3d: error: ': $err"
  elif ! grep -Eq -- "$pattern" "$tmp/err"; then
    fail "$name" "message does not match /$pattern/: $err"
  else
    pass "$name"
  fi
}

# json_field KEY: the value of KEY in the last stdout line, as JSON.
json_field() {
  tail -n 1 "$tmp/out" | python3 -c 'import json,sys; print(json.dumps(json.loads(sys.stdin.read())[sys.argv[1]]))' "$1"
}

# The JSON without the run-dependent keys, for comparing runs.
json_result() {
  tail -n 1 "$tmp/out" | python3 -c '
import json, sys
d = json.loads(sys.stdin.read())
for key in ("cloud", "seconds", "out"):
    d.pop(key, None)
print(json.dumps(d, sort_keys=True))'
}

if [ ! -x "$bin" ]; then
  echo "FAIL the holes3d binary '$bin' is not an executable file"
  echo "0 passed, 1 failed"
  exit 1
fi

in=$tmp/in
mkdir "$in"
if ! n=$(python3 "$here/make_inputs.py" "$in"); then
  echo "FAIL make_inputs.py"
  echo "0 passed, 1 failed"
  exit 1
fi
medium_n=$(python3 -c 'import sys; d=open(sys.argv[1],"rb").read(200).decode("latin1"); print(d.split("element vertex ")[1].split()[0])' "$in/medium.ply")

# ---------------------------------------------------------------- files
expect_error "missing file" "$in/missing.ply: no such file" betti "$in/missing.ply"
expect_error "directory" "$in/dir.ply: is a directory" betti "$in/dir.ply"
expect_error "empty file" "$in/empty.ply: the file is empty" betti "$in/empty.ply"
expect_error "unknown extension" "cloud.txt: unknown extension '.txt'; supported: .ply, .xyz, .off" \
  betti "$in/cloud.txt"
expect_error "no extension" "noextension: no file extension; supported: .ply" betti "$in/noextension"
expect_error "only comments" "comments_only.xyz: the file holds no points" betti "$in/comments_only.xyz"

# ---------------------------------------------------------------- PLY
expect_error "ply: unknown property type" "bad_type.ply: PLY header line 5: unknown property type 'floot'" \
  betti "$in/bad_type.ply"
expect_error "ply: no end_header" "no_end_header.ply: malformed PLY header: no 'end_header'" \
  betti "$in/no_end_header.ply"
expect_error "ply: no z property" "no_z.ply: .*no 'z' property" betti "$in/no_z.ply"
expect_error "ply: list coordinates" "list_x.ply: PLY vertex property 'x' is a list; coordinates must be scalars" \
  betti "$in/list_x.ply"
expect_error "ply: unknown format" "bad_format.ply: PLY header line 2: unknown format 'binary_middle_endian'" \
  betti "$in/bad_format.ply"
expect_error "ply: property before element" "property_first.ply: PLY header line 3: 'property' before any 'element'" \
  betti "$in/property_first.ply"
expect_error "ply: truncated binary" "truncated.ply: truncated binary PLY: the header declares $n vertices of 12 bytes.*$((n - 1)) complete vertices" \
  betti "$in/truncated.ply"
expect_error "ply: binary, more vertices declared" "more_declared_binary.ply: truncated binary PLY: the header declares $((n + 100)) vertices" \
  betti "$in/more_declared_binary.ply"
expect_error "ply: ascii, more vertices declared" "more_declared_ascii.ply: the header declares $((n + 100)) vertices, the file ends after $n" \
  betti "$in/more_declared_ascii.ply"
expect_error "ply: ascii, fewer vertices declared" "fewer_declared_ascii.ply: line [0-9]+: data after the $((n - 5)) declared vertices" \
  betti "$in/fewer_declared_ascii.ply"
expect_error "ply: binary, trailing bytes" "trailing_bytes.ply: 4 bytes follow the $n declared vertices" \
  betti "$in/trailing_bytes.ply"
expect_error "ply: ascii, two vertices per line" "two_per_line.ply: vertex 0 \(line 9\): 6 values, the header declares fewer" \
  betti "$in/two_per_line.ply"
expect_error "ply: ascii, short line" "short_line.ply: vertex 1 \(line 10\): too few values" betti "$in/short_line.ply"
expect_error "ply: ascii, float overflow" "float_overflow.ply: vertex 1 \(line 10\): coordinate x is '1e39', out of the range of float" \
  betti "$in/float_overflow.ply"
expect_error "ply: not a PLY file" "garbage.ply: not a PLY file: the first line is not 'ply'" betti "$in/garbage.ply"
expect_error "ply: ascii NaN" "nan_ascii.ply: vertex 3 \(line 12\): coordinate y is NaN" betti "$in/nan_ascii.ply"
expect_error "ply: binary NaN" "nan_binary.ply: vertex 5 \(byte 201\): coordinate y is NaN" betti "$in/nan_binary.ply"
expect_error "ply: binary Inf" "inf_binary.ply: vertex 7 \(byte 225\): coordinate x is infinite" betti "$in/inf_binary.ply"
expect_error "ply: negative list count" "negative_list.ply: vertex 5 \(byte [0-9]+\): list 'vertex__indices' has the count -3 \(short\); a count must be >= 0" \
  detect "$in/negative_list.ply" --out "$in/bad_lists"
expect_error "ply: list count beyond the file" "huge_list.ply: vertex 0 \(byte [0-9]+\): list 'l' declares 2000000000 items of 4 bytes \(int\), more than the [0-9]+ bytes left" \
  detect "$in/huge_list.ply" --out "$in/bad_lists"
expect_error "ply: 2 points" "two_points.ply: only 2 points; at least 3 are needed" betti "$in/two_points.ply"

# ---------------------------------------------------------------- XYZ and OFF
expect_error "xyz: NaN" "nan.xyz: point 1 \(line 2\): coordinate y is NaN" betti "$in/nan.xyz"
expect_error "xyz: Inf" "inf.xyz: point 2 \(line 3\): coordinate z is infinite" betti "$in/inf.xyz"
expect_error "xyz: word" "word.xyz: point 2 \(line 3\): coordinate y is 'abc', not a number" betti "$in/word.xyz"
expect_error "xyz: four values" "four_values.xyz: point 2 \(line 3\): expected 3 or 6 numbers" betti "$in/four_values.xyz"
expect_error "xyz: count line mismatch" "count_mismatch.xyz: the first line declares 5 points, the file holds 3" \
  betti "$in/count_mismatch.xyz"
expect_error "xyz: binary garbage" "garbage.xyz: point 0 \(line 1\): " betti "$in/garbage.xyz"
expect_error "xyz: 2 points" "two_points.xyz: only 2 points; at least 3 are needed" betti "$in/two_points.xyz"
expect_error "off: bad header" "bad_header.off: line 1: not an OFF file" betti "$in/bad_header.off"
expect_error "off: fewer vertices" "short.off: the header declares 5 vertices, the file ends after 3" \
  betti "$in/short.off"
expect_error "off: a vertex count the file cannot hold" "huge.off: line 2: the header declares 4000000000 vertices, more than the 18 bytes after it can hold" \
  betti "$in/huge.off"
expect_error "off: NaN" "nan.off: vertex 2 \(line 5\): coordinate y is NaN" betti "$in/nan.off"

# ---------------------------------------------------------------- parameters
good=$in/good_le.ply
expect_error "radius 0" "--radius: must be positive, got '0'" betti "$good" --radius 0
expect_error "radius -1" "--radius: must be positive, got '-1'" betti "$good" --radius -1
expect_error "radius=-1" "--radius: must be positive, got '-1'" betti "$good" --radius=-1
expect_error "radius abc" "--radius: 'abc' is not a number" betti "$good" --radius abc
expect_error "radius 1.5x" "--radius: '1.5x' is not a number" betti "$good" --radius 1.5x
expect_error "radius nan" "--radius: must be a finite number, got 'nan'" betti "$good" --radius nan
expect_error "radius inf" "--radius: must be a finite number, got 'inf'" betti "$good" --radius inf
expect_error "radius 1e999" "--radius: '1e999' is out of the range" betti "$good" --radius 1e999
expect_error "radius huge" "--radius 1e\+09 would put about [0-9]+ points in each neighbourhood.*a --radius up to about [0-9.e+-]+ fits" \
  betti "$good" --radius 1e9
expect_error "default radius inflated by an outlier" "the default radius \(2.5 x spacing, about [0-9.e+]+\) would put about [0-9]+ points in each neighbourhood.*outliers" \
  betti "$in/outlier.ply"
expect_error "k 0" "--k: must be at least 1, got '0'" betti "$good" --k 0
expect_error "k -3" "--k: must be an integer >= 1, got '-3'" betti "$good" --k=-3
expect_error "k 2.5" "--k: must be an integer >= 1, got '2.5'" betti "$good" --k 2.5
expect_error "k huge" "--k: '99999999999999999999999' is too large" betti "$good" --k 99999999999999999999999
expect_error "threads 0" "--threads: must be at least 1, got '0'" betti "$good" --threads 0
expect_error "threads abc" "--threads: must be an integer >= 1, got 'abc'" betti "$good" --threads abc
expect_error "no command" "subcommand" 
expect_error "unknown command" "holes" holes "$good"
expect_error "unknown option" "--frobnicate" betti "$good" --frobnicate
expect_error "missing cloud" "CLOUD" betti
expect_error "cycles without --out" "--out" cycles "$good"
expect_error "out: missing directory" "$in/nowhere/c.txt: cannot create the output file: No such file or directory" \
  cycles "$good" --out "$in/nowhere/c.txt"
expect_error "out: parent is a file" "$in/not_a_dir/c.txt: cannot create the output file: Not a directory" \
  cycles "$good" --out "$in/not_a_dir/c.txt"
expect_error "out: is a directory" "$in/dir.ply: is a directory; --out needs a file name" \
  cycles "$good" --out "$in/dir.ply"
# The output is checked before the input is even read.
expect_error "out: checked first" "$in/nowhere/c.txt: cannot create" \
  cycles "$in/missing.ply" --out "$in/nowhere/c.txt"

# ---------------------------------------------------------------- good inputs
run betti "$good"
if [ "$rc" -ne 0 ]; then
  fail "binary PLY" "exit code $rc: $(cat "$tmp/err")"
  reference=""
else
  reference=$(json_result)
  keys_ok=$(tail -n 1 "$tmp/out" | python3 -c '
import json, sys
d = json.loads(sys.stdin.read())
need = ["points", "spacing", "radius", "k", "edges", "triangles", "betti_0", "betti_1",
        "essential_edges", "seconds"]
seconds = ["read", "neighborhood", "rips", "persistence", "total"]
ok = all(k in d for k in need) and all(k in d["seconds"] for k in seconds)
ok = ok and d["betti_0"] == 1 and d["betti_1"] == 1 and d["points"] == int(sys.argv[1])
ok = ok and len(d["essential_edges"]) == 1
ok = ok and all(0 <= u < v < d["points"] for u, v in d["essential_edges"])
print("yes" if ok else "no: " + json.dumps(d))' "$n")
  if [ "$keys_ok" = yes ]; then pass "binary PLY: JSON keys, betti_0 = 1, betti_1 = 1"; else fail "binary PLY: JSON" "$keys_ok"; fi
  if grep -q '^holes3d: reading' "$tmp/err"; then
    fail "no progress lines off a terminal" "$(cat "$tmp/err")"
  elif grep -q 'betti_1 *1' "$tmp/err"; then
    pass "summary on stderr, no progress lines off a terminal"
  else
    fail "summary on stderr" "$(cat "$tmp/err")"
  fi
fi

for file in good_ascii.ply good_be_double.ply good_faces.PLY good_normals.xyz good_count.xyz good.off good_noff.off; do
  run betti "$in/$file"
  if [ "$rc" -ne 0 ]; then
    fail "$file" "exit code $rc: $(cat "$tmp/err")"
  elif [ "$(json_result)" != "$reference" ]; then
    fail "$file" "result differs from the binary PLY: $(json_result)"
  else
    pass "$file: same result as the binary PLY"
  fi
done

run betti "$good" --threads 1
if [ "$rc" -eq 0 ] && [ "$(json_result)" = "$reference" ]; then
  pass "--threads 1: same result"
else
  fail "--threads 1" "rc $rc: $(json_result)"
fi

run betti "$in/duplicates.xyz"
if [ "$rc" -eq 0 ] && [ "$(json_field betti_1)" = 1 ] && [ "$(json_field betti_0)" = 1 ]; then
  pass "duplicate points accepted"
else
  fail "duplicate points" "rc $rc: $(head -c 300 "$tmp/err")"
fi

run betti "$good" --radius 2.2 --k 6 -q
if [ "$rc" -eq 0 ] && [ "$(json_field radius)" = 2.2 ] && [ "$(json_field k)" = 6 ] && [ ! -s "$tmp/err" ]; then
  pass "--radius, --k, --quiet"
else
  fail "--radius, --k, --quiet" "rc $rc: $(head -c 300 "$tmp/err") $(json_field radius)"
fi

cycles_file=$in/out/cycles.txt
mkdir "$in/out"
run cycles "$good" --out "$cycles_file"
if [ "$rc" -ne 0 ]; then
  fail "cycles" "exit code $rc: $(cat "$tmp/err")"
else
  check=$(python3 - "$cycles_file" "$n" "$(tail -n 1 "$tmp/out")" <<'PY'
import json, sys
lines = open(sys.argv[1]).read().splitlines()
n = int(sys.argv[2])
d = json.loads(sys.argv[3])
problems = []
if len(lines) != 1:
    problems.append("%d lines" % len(lines))
for line in lines:
    words = line.split()
    if words[0] != "unknown":
        problems.append("line starts with " + words[0])
    ids = [int(w) for w in words[1:]]
    if len(ids) < 3 or len(set(ids)) != len(ids) or not all(0 <= i < n for i in ids):
        problems.append("bad ids " + line[:80])
if d.get("cycles") != 1 or d.get("not_holes") != 0 or d.get("betti_1") != 1:
    problems.append("json " + json.dumps(d))
print("; ".join(problems) or "ok")
PY
)
  if [ "$check" = ok ]; then pass "cycles: one 'unknown' line with valid ids"; else fail "cycles" "$check"; fi
  leftovers=$(ls "$in/out" | grep -v '^cycles.txt$')
  if [ -z "$leftovers" ]; then pass "cycles: no temporary file left"; else fail "cycles: temporary left" "$leftovers"; fi
fi
# A failed run leaves neither the output nor a temporary.
run cycles "$in/nan.xyz" --out "$in/out/failed.txt"
if [ "$rc" -eq 2 ] && [ "$(ls "$in/out")" = cycles.txt ]; then
  pass "cycles: failed run writes nothing"
else
  fail "cycles: failed run" "rc $rc, files: $(ls "$in/out")"
fi

# ---------------------------------------------------------------- detect
detect_files="boundary.txt loops.txt points.ply report.json view.html"

# check_detect_dir DIR N JSON_LINE [MIN_LOOPS]: the five files are there, alone, and consistent
# with each other, with N points, and with the JSON line; prints "ok" or the problems.
check_detect_dir() {
  python3 - "$@" <<'PY'
import json, os, struct, sys
out, n, line = sys.argv[1], int(sys.argv[2]), json.loads(sys.argv[3])
min_loops = int(sys.argv[4]) if len(sys.argv) > 4 else 1
problems = []
names = sorted(os.listdir(out))
if names != ["boundary.txt", "loops.txt", "points.ply", "report.json", "view.html"]:
    problems.append("files: %s" % names)
    print("; ".join(problems))
    sys.exit()
boundary = [int(w) for w in open(os.path.join(out, "boundary.txt")).read().split()]
if boundary != sorted(set(boundary)) or not all(0 <= p < n for p in boundary) or not boundary:
    problems.append("boundary.txt: not sorted unique ids < n")
loops = []
for text in open(os.path.join(out, "loops.txt")).read().splitlines():
    words = text.split()
    if words[0] not in ("surface", "physical", "outer", "unknown"):
        problems.append("loops.txt: type " + words[0])
    ids = [int(w) for w in words[1:]]
    if len(ids) < 3 or len(set(ids)) != len(ids) or not all(0 <= p < n for p in ids):
        problems.append("loops.txt: bad ids " + text[:80])
    if not set(ids) <= set(boundary):
        problems.append("loops.txt: loop points missing from boundary.txt")
    loops.append((words[0], ids))
if len(loops) < min_loops:
    problems.append("%d loops, expected at least %d" % (len(loops), min_loops))
report = json.load(open(os.path.join(out, "report.json")))
keys = ["cloud", "points", "threads", "normals", "default_radius", "options", "diagnostics",
        "seconds", "loops", "open_outer_borders"]
problems += ["report.json: no " + k for k in keys if k not in report]
# Every field the structs document (Detection_options, Detection_diagnostics, Loop_metrics).
option_keys = ["neighborhood", "criteria", "threshold", "graph", "method", "boundary",
               "reduction", "hole_classification", "hole_plane", "patch_rule", "outer_occupancy",
               "min_hole_radius_factor", "rimless_min_radius_factor", "chain_rule",
               "chain_cover_factor", "open_chain_factor", "notch_fraction", "rim_band_factor",
               "structured_sampling_irregularity"]
diagnostic_keys = ["scale", "sampling_irregularity", "betti_0", "betti_1", "graph_edges",
                   "boundary_graph_edges", "searches", "candidates", "boundary_points",
                   "open_chains", "warnings"]
metric_keys = ["vertex_count", "mean_probability", "interior_points", "interior_occupancy",
               "data_side", "data_side_spread", "empty_radius", "centre", "length", "area",
               "plane_rms", "longest_step", "closed", "plane_point", "plane_normal"]
if not problems:
    problems += ["report.json: no options." + k for k in option_keys if k not in report["options"]]
    problems += ["report.json: no diagnostics." + k for k in diagnostic_keys
                 if k not in report["diagnostics"]]
if not problems:
    borders = report["open_outer_borders"]
    if report["points"] != n or len(report["loops"]) + len(borders) != len(loops):
        problems.append("report.json: points or loops do not match")
    # The open outer borders follow the loops in loops.txt.
    elif [("outer", b) for b in borders] != loops[len(report["loops"]):]:
        problems.append("report.json: open_outer_borders are not loops.txt's last lines")
    if report["diagnostics"]["boundary_points"] != len(boundary):
        problems.append("report.json: boundary_points")
    for entry, (kind, ids) in zip(report["loops"], loops):
        chosen = entry.get(entry["chosen"])
        if entry["type"] != kind or chosen is None or chosen["vertices"] != ids:
            problems.append("report.json: loop %d is not loops.txt's" % entry["index"])
        for boundary_kind in ("minimal", "search", "constricted"):
            if boundary_kind in entry:
                problems += ["report.json: no metrics." + k for k in metric_keys
                             if k not in entry[boundary_kind]["metrics"]]
    for stage in ("read", "neighborhood", "total"):
        if stage not in report["seconds"]:
            problems.append("report.json: no seconds." + stage)
data = open(os.path.join(out, "points.ply"), "rb").read()
end = data.find(b"end_header\n") + len(b"end_header\n")
header = data[:end].decode("ascii").splitlines()
props = [l.split()[1:] for l in header if l.startswith("property")]
expected = [["float", "x"], ["float", "y"], ["float", "z"], ["float", "probability"],
            ["uchar", "boundary"], ["int", "loop"], ["uchar", "red"], ["uchar", "green"],
            ["uchar", "blue"]]
if "format binary_little_endian 1.0" not in header or "element vertex %d" % n not in header:
    problems.append("points.ply: header " + repr(header[:5]))
elif props != expected:
    problems.append("points.ply: properties %s" % props)
elif len(data) - end != 24 * n:
    problems.append("points.ply: %d data bytes for %d points" % (len(data) - end, n))
else:
    flags, on_loop = [], {}
    for p in range(n):
        _, _, _, pi, flag, loop = struct.unpack_from("<4fBi", data, end + 24 * p)
        flags.append(flag)
        if not 0 <= pi <= 1 or loop < -1 or loop >= len(loops):
            problems.append("points.ply: point %d: probability %g, loop %d" % (p, pi, loop))
            break
        if loop >= 0:
            on_loop.setdefault(loop, []).append(p)
    if [p for p in range(n) if flags[p]] != boundary:
        problems.append("points.ply: boundary flags differ from boundary.txt")
    if any(not set(ps) <= set(loops[l][1]) for l, ps in on_loop.items()):
        problems.append("points.ply: a loop id names a point not on that loop")
if line.get("command") != "detect" or line.get("out") != out or line.get("points") != n:
    problems.append("JSON line: " + json.dumps(line)[:200])
elif (line.get("loops") + line.get("open_outer_borders") != len(loops)
      or line.get("boundary_points") != len(boundary)):
    problems.append("JSON line counts: " + json.dumps(line)[:200])
elif sum(line["loop_types"].values()) != line["loops"]:
    problems.append("JSON line loop_types: " + json.dumps(line["loop_types"]))
print("; ".join(problems) or "ok")
PY
}

expect_error "detect: bad --method" "--method: must be one of combined, feature, topological; got 'best'" \
  detect "$good" --method best
expect_error "detect: bad --surface-rule" "--surface-rule: must be one of not_physical, parallel_chain; got 'flat'" \
  detect "$good" --surface-rule flat
expect_error "detect: bad --hole-plane" "--hole-plane: must be one of sight, opening, boundary; got 'tilted'" \
  detect "$good" --hole-plane tilted
expect_error "detect: bad --chain-rule" "--chain-rule: must be one of chain_cover, longest_path; got 'all'" \
  detect "$good" --chain-rule all
expect_error "detect: --rim-band not a number" "--rim-band: 'wide' is not a number" \
  detect "$good" --rim-band wide
expect_error "detect: --rim-band negative" "--rim-band: must be at least 0, got '-1'" \
  detect "$good" --rim-band -1
expect_error "detect: --notch-fraction above 1" "--notch-fraction: must be between 0 and 1, got '2'" \
  detect "$good" --notch-fraction 2
expect_error "detect: --link-threshold below 0" "--link-threshold: must be between 0 and 1, got '-1'" \
  detect "$good" --link-threshold -1
expect_error "detect: bad --boundary" "--boundary: must be one of tightest, minimal, search, constricted; got 'loose'" \
  detect "$good" --boundary loose
expect_error "detect: --threshold above 1" "--threshold: must be between 0 and 1, got '1.5'" \
  detect "$good" --threshold 1.5
expect_error "detect: --threshold below 0" "--threshold: must be between 0 and 1, got '-0.1'" \
  detect "$good" --threshold -0.1
expect_error "detect: --threshold nan" "--threshold: must be a finite number, got 'nan'" \
  detect "$good" --threshold nan
expect_error "detect: --threshold abc" "--threshold: 'abc' is not a number" detect "$good" --threshold abc
expect_error "detect: bad input" "nan.xyz: point 1 \(line 2\): coordinate y is NaN" detect "$in/nan.xyz"
expect_error "detect: --out under a file" "$in/not_a_dir/d: cannot create the output directory: Not a directory" \
  detect "$good" --out "$in/not_a_dir/d"
expect_error "detect: --out in /proc" "/proc/holes3d-test: cannot create the output directory" \
  detect "$good" --out /proc/holes3d-test
expect_error "detect: --out is a file" "$in/not_a_dir: exists and is not a directory" \
  detect "$good" --out "$in/not_a_dir"
# The output directory is checked before the input is even read.
expect_error "detect: --out checked first" "$in/not_a_dir/d: cannot create" \
  detect "$in/missing.ply" --out "$in/not_a_dir/d"
expect_error "detect: --svg in a missing directory" "$in/no_dir/v.svg: cannot create the output file" \
  detect "$good" --out "$in/d_svg" --svg "$in/no_dir/v.svg"
if [ ! -e "$in/d_svg" ]; then pass "detect: a bad --svg creates no directory"; else fail "detect: bad --svg" "created $in/d_svg"; fi
# With the default directory, named after the cloud, a missing cloud is the error.
expect_error "detect: missing cloud" "$in/missing.ply: no such file" detect "$in/missing.ply"
if [ ! -e "$in/missing.holes" ]; then pass "detect: missing cloud creates no directory"; else fail "detect: missing cloud" "created $in/missing.holes"; fi

mkdir "$in/det"
cp "$good" "$in/det/cloud.ply"
run detect "$in/det/cloud.ply"
if [ "$rc" -ne 0 ]; then
  fail "detect: default directory" "exit code $rc: $(head -c 600 "$tmp/err")"
else
  check=$(check_detect_dir "$in/det/cloud.holes" "$n" "$(tail -n 1 "$tmp/out")" 2)
  if [ "$check" = ok ]; then pass "detect: default directory NAME.holes, four consistent files"; else fail "detect: default directory" "$check"; fi
  if [ "$(json_field betti_1)" = 1 ] && [ "$(json_field holes)" -ge 1 ]; then
    pass "detect: betti_1 = 1, at least one hole"
  else
    fail "detect: the hole" "$(tail -n 1 "$tmp/out")"
  fi
  if grep -q '^holes3d: reading' "$tmp/err"; then
    fail "detect: no progress lines off a terminal" "$(cat "$tmp/err")"
  elif grep -q '^  loops  *[0-9]' "$tmp/err"; then
    pass "detect: summary on stderr, no progress lines off a terminal"
  else
    fail "detect: summary on stderr" "$(cat "$tmp/err")"
  fi
fi

# points.ply holds the input's coordinates: read back, it is the same cloud.
run betti "$in/det/cloud.holes/points.ply"
if [ "$rc" -eq 0 ] && [ "$(json_result)" = "$reference" ]; then
  pass "detect: points.ply reads back as the input cloud"
else
  fail "detect: points.ply read back" "rc $rc: $(head -c 300 "$tmp/err") $(json_result)"
fi

run detect "$good" --out "$in/det/new/nested" --threads 1 -q
if [ "$rc" -ne 0 ]; then
  fail "detect: --out" "exit code $rc: $(head -c 600 "$tmp/err")"
else
  check=$(check_detect_dir "$in/det/new/nested" "$n" "$(tail -n 1 "$tmp/out")" 2)
  if [ "$check" = ok ] && [ ! -s "$tmp/err" ]; then pass "detect: --out creates the directory, --quiet"; else fail "detect: --out" "$check $(head -c 300 "$tmp/err")"; fi
  same=yes
  for file in boundary.txt loops.txt points.ply; do
    cmp -s "$in/det/cloud.holes/$file" "$in/det/new/nested/$file" || same="no: $file differs"
  done
  if [ "$same" = yes ]; then pass "detect: --threads 1 writes the same files"; else fail "detect: --threads 1" "$same"; fi
fi

run detect "$good" --out "$in/det/options" --method feature --boundary search --threshold 0.25 --radius 2.2 --k 8 --surface-rule parallel_chain --hole-plane boundary --chain-rule longest_path --notch-fraction 0 --rim-band 1.5 --structured-irregularity 0 --link-threshold 0.4
if [ "$rc" -ne 0 ]; then
  fail "detect: options" "exit code $rc: $(head -c 600 "$tmp/err")"
else
  check=$(python3 - "$in/det/options/report.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
o = d["options"]
got = {"method": o["method"], "boundary": o["boundary"], "threshold": o["threshold"],
       "radius": o["neighborhood"]["epsilon"], "k": o["neighborhood"]["k"],
       "default_radius": d["default_radius"], "betti_0": d["diagnostics"]["betti_0"],
       "betti_1": d["diagnostics"]["betti_1"],
       "surface_rule": o["hole_classification"]["surface_rule"], "hole_plane": o["hole_plane"],
       "chain_rule": o["chain_rule"], "notch_fraction": o["notch_fraction"],
       "rim_band_factor": o["rim_band_factor"],
       "structured_sampling_irregularity": o["structured_sampling_irregularity"],
       "structured_link_threshold": o["structured_link_threshold"],
       "warnings": isinstance(d["diagnostics"]["warnings"], list)}
want = {"method": "feature", "boundary": "search", "threshold": 0.25, "radius": 2.2, "k": 8,
        "default_radius": False, "betti_0": None, "betti_1": None,
        "surface_rule": "parallel_chain", "hole_plane": "boundary", "chain_rule": "longest_path",
        "notch_fraction": 0, "rim_band_factor": 1.5, "structured_sampling_irregularity": 0,
        "structured_link_threshold": 0.4, "warnings": True}
bad = {k: got[k] for k, v in want.items() if got[k] != v}
bad.update({"chosen": h["chosen"] for h in d["loops"] if h["chosen"] != "search"})
print("ok" if not bad else json.dumps(bad))
PY
)
  if [ "$check" = ok ]; then pass "detect: options recorded in report.json"; else fail "detect: options" "$check"; fi
fi

# The file's normals are used when it has some; --estimate-normals ignores them.
with_normals=$here/../../data/plate_drilled_scan.normals.ply
for flag in "" --estimate-normals; do
  run detect "$with_normals" --out "$in/det/normals$flag" -q $flag
  want=$([ -z "$flag" ] && echo file || echo estimated)
  got=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["normals"])' "$in/det/normals$flag/report.json" 2>/dev/null)
  if [ "$rc" -eq 0 ] && [ "$got" = "$want" ]; then pass "detect: normals $want ${flag}"; else fail "detect: normals ${flag}" "exit code $rc, normals '$got': $(head -c 300 "$tmp/err")"; fi
done

# A failed run leaves an earlier result untouched, no temporary, and no directory it created.
cp -r "$in/det/cloud.holes" "$in/det/previous"
run detect "$good" --out "$in/det/cloud.holes" --radius 1e9
if [ "$rc" -eq 2 ] && diff -r "$in/det/previous" "$in/det/cloud.holes" >/dev/null; then
  pass "detect: failed run keeps the previous files, no temporary"
else
  fail "detect: failed run over a result" "rc $rc: $(ls "$in/det/cloud.holes")"
fi
run detect "$in/nan.xyz" --out "$in/det/fresh/sub"
if [ "$rc" -eq 2 ] && [ ! -e "$in/det/fresh" ]; then
  pass "detect: failed run removes the directories it created"
else
  fail "detect: failed run" "rc $rc: $(ls -R "$in/det/fresh" 2>&1)"
fi

# ---------------------------------------------------------------- bad inputs for detect
# The reader errors reach detect with the same messages, before any output is created.
for case in "empty.ply|the file is empty" \
  "truncated.ply|truncated binary PLY: the header declares $n vertices" \
  "more_declared_binary.ply|truncated binary PLY: the header declares $((n + 100)) vertices" \
  "more_declared_ascii.ply|the header declares $((n + 100)) vertices, the file ends after $n" \
  "list_x.ply|PLY vertex property 'x' is a list" \
  "garbage.ply|not a PLY file: the first line is not 'ply'" \
  "nan_binary.ply|vertex 5 \\(byte 201\\): coordinate y is NaN" "inf_binary.ply|vertex 7 \\(byte 225\\): coordinate x is infinite" \
  "nan.xyz|point 1 \\(line 2\\): coordinate y is NaN" "inf.xyz|point 2 \\(line 3\\): coordinate z is infinite" "two_points.ply|only 2 points"; do
  file=${case%%|*}
  expect_error "detect: $file" "$file: ${case#*|}" detect "$in/$file" --out "$in/bad_detect/out"
done
if [ ! -e "$in/bad_detect" ]; then pass "detect: bad inputs create no directory"; else fail "detect: bad inputs" "created $in/bad_detect"; fi

# ---------------------------------------------------------------- unwritable output
# Reported before the cloud is read: the message is the only output.
expect_error "detect: --out an existing unwritable directory" "/sys/boundary.txt: cannot create the output file: Permission denied" \
  detect "$good" --out /sys
expect_error "detect: --out unwritable, cloud not read" "/sys/boundary.txt: cannot create the output file" \
  detect "$in/garbage.ply" --out /sys
expect_error "cycles: --out in an unwritable directory" "/sys/c.txt: cannot create the output file: Permission denied" \
  cycles "$in/garbage.ply" --out /sys/c.txt

# ---------------------------------------------------------------- degenerate geometry
# check_loops DIR CHECK: runs the python CHECK on loops = [(type, [ids])] and boundary = [ids]
# of DIR; prints "ok" or the problem.
check_loops() {
  python3 - "$1" "$2" <<'PY'
import os, sys
out, check = sys.argv[1], sys.argv[2]
loops = [(l.split()[0], [int(w) for w in l.split()[1:]])
         for l in open(os.path.join(out, "loops.txt")).read().splitlines()]
boundary = [int(w) for w in open(os.path.join(out, "boundary.txt")).read().split()]
def canonical(ids):  # up to rotation and direction
    i = ids.index(min(ids))
    r = ids[i:] + ids[:i]
    return tuple(r if len(r) < 3 or r[1] < r[-1] else [r[0]] + r[1:][::-1])
problem = eval(check)
print(problem or "ok")
PY
}
# expect_detect NAME CHECK ARGS...: exit code 0, then check_loops on the --out directory, which
# must be the last two arguments.
expect_detect() {
  local name=$1 check=$2
  shift 2
  run "$@"
  if [ "$rc" -ne 0 ]; then
    fail "$name" "exit code $rc: $(head -c 400 "$tmp/err")"
    return
  fi
  local result
  result=$(check_loops "${*: -1}" "$check")
  if [ "$result" = ok ]; then pass "$name"; else fail "$name" "$result"; fi
}
# expect_betti NAME BETA0 BETA1 STDERR_PATTERN ARGS...: exit 0, the Betti numbers, and stderr
# matching the pattern ("^$": empty, with -q).
expect_betti() {
  local name=$1 b0=$2 b1=$3 pattern=$4
  shift 4
  run betti "$@"
  if [ "$rc" -ne 0 ]; then
    fail "$name" "exit code $rc: $(head -c 400 "$tmp/err")"
  elif [ "$(json_field betti_0)" != "$b0" ] || [ "$(json_field betti_1)" != "$b1" ]; then
    fail "$name" "betti_0 $(json_field betti_0), betti_1 $(json_field betti_1), expected $b0, $b1"
  elif ! grep -Eq -- "$pattern" "$tmp/err" && ! { [ "$pattern" = '^$' ] && [ ! -s "$tmp/err" ]; }; then
    fail "$name" "stderr does not match /$pattern/: $(head -c 400 "$tmp/err")"
  else
    pass "$name"
  fi
}
whole_cloud="warning: --radius 1e\+09 spans the whole cloud: every pair of points is joined, so no hole can be seen at this scale; the default radius would be about 6.69"

# Coordinates near 1e9 (doubles): the same complex, the same boundary points and loops as the
# cloud at the origin.
run betti "$in/offset_1e9.ply"
offset_result=$(json_result | python3 -c 'import json,sys; d=json.load(sys.stdin); print([d[k] for k in ("betti_0","betti_1","edges","triangles","essential_edges")])')
reference_result=$(echo "$reference" | python3 -c 'import json,sys; d=json.load(sys.stdin); print([d[k] for k in ("betti_0","betti_1","edges","triangles","essential_edges")])')
if [ "$rc" -eq 0 ] && [ "$offset_result" = "$reference_result" ]; then
  pass "offset 1e9: betti gives the complex of the cloud at the origin"
else
  fail "offset 1e9: betti" "rc $rc: $offset_result, expected $reference_result"
fi
expect_detect "offset 1e9: detect gives the boundary points and loops of the cloud at the origin" \
  "(open('$in/det/cloud.holes/boundary.txt').read() != open('$in/d_offset/boundary.txt').read() and 'boundary.txt differs') or \
   (sorted((t, canonical(l)) for t, l in loops) != sorted((l.split()[0], canonical([int(w) for w in l.split()[1:]])) for l in open('$in/det/cloud.holes/loops.txt')) and 'loops differ')" \
  detect "$in/offset_1e9.ply" -q --out "$in/d_offset"

# All points identical: no spacing, so no default radius; any radius joins them all.
expect_error "identical points: betti" "identical.xyz: the average spacing is 0 \(each point coincides with its 6 nearest neighbours\); pass --radius" \
  betti "$in/identical.xyz"
expect_error "identical points: detect" "identical.xyz: the average spacing is 0" detect "$in/identical.xyz" --out "$in/d_identical"
expect_betti "identical points, --radius 1: betti betti_0 = 1, betti_1 = 0, a warning" 1 0 \
  "warning: --radius 1 spans the whole cloud" "$in/identical.xyz" --radius 1 -q
expect_detect "identical points, --radius 1: detect finds no loop" \
  "(loops or boundary) and 'loops %s' % loops" detect "$in/identical.xyz" --radius 1 -q --out "$in/d_identical"

# Coordinates whose squared differences overflow or vanish: refused, not measured as garbage.
expect_error "huge span: detect" "huge_span.xyz: the coordinates span 5.4e\+307, more than 1e150: squared distances would overflow; scale the cloud" \
  detect "$in/huge_span.xyz" --out "$in/d_span"
expect_error "tiny span: betti" "tiny_span.xyz: the coordinates span only 9e-300, less than 1e-150: squared distances would vanish; scale the cloud" \
  betti "$in/tiny_span.xyz"

# Collinear points: connected, no loop. (The chain cover reports the line itself as an open
# boundary chain: every point of it has the max-angle gap of a border.)
expect_betti "collinear: betti betti_0 = 1, betti_1 = 0" 1 0 '^$' "$in/collinear.xyz" -q
expect_detect "collinear: detect finds no loop" "loops and 'loops %s' % loops" \
  detect "$in/collinear.xyz" -q --out "$in/d_collinear"

# An exact 30 x 30 grid (ids i * 30 + j): every distance ties; one outer loop on the border.
expect_betti "flat grid: betti betti_0 = 1, betti_1 = 0" 1 0 '^$' "$in/flat_grid.xyz" -q
expect_detect "flat grid: detect finds one outer loop, within one spacing of the border" \
  "(len(loops) != 1 or loops[0][0] != 'outer' or len(loops[0][1]) < 100 or \
    any(min(i // 30, i % 30, 29 - i // 30, 29 - i % 30) > 1 for i in loops[0][1])) and 'loops %s' % loops" \
  detect "$in/flat_grid.xyz" -q --out "$in/d_grid"

# Two copies of the cloud far apart: two components, and each copy has the loops of the other.
expect_betti "two clusters: betti betti_0 = 2, betti_1 = 2" 2 2 '^$' "$in/two_clusters.ply" -q
expect_detect "two clusters: detect finds the same loops in both (ids shifted by $n)" \
  "(len(loops) != 4 or sorted(t for t, l in loops) != ['outer', 'outer', 'surface', 'surface'] or \
    sorted((t, canonical([i - $n for i in l])) for t, l in loops if min(l) >= $n) != \
    sorted((t, canonical(l)) for t, l in loops if max(l) < $n)) and 'loops %s' % [(t, len(l), min(l)) for t, l in loops]" \
  detect "$in/two_clusters.ply" -q --out "$in/d_clusters"

# A radius below the nearest-neighbour distances: refused, with the default named.
expect_error "tiny radius: betti" "--radius 1e-06: most points have no other point within it \(an estimated 0 pairs for $n points\), so the complex would be isolated points; the default radius would be about 2.44" \
  betti "$good" --radius 1e-6
expect_error "tiny radius: detect" "--radius 1e-06: most points have no other point within it" \
  detect "$good" --radius 1e-6 --out "$in/d_tiny"
expect_error "tiny radius: cycles" "--radius 0.3: most points have no other point within it" \
  cycles "$good" --radius 0.3 --out "$in/d_tiny.txt"
if [ ! -e "$in/d_tiny" ] && [ ! -e "$in/d_tiny.txt" ]; then pass "tiny radius: no output"; else fail "tiny radius" "output left"; fi

# A radius spanning a small cloud: the complete graph, allowed with a warning.
run betti "$in/small_circle.xyz" --radius 1e9 -q
if [ "$rc" -eq 0 ] && [ "$(json_field betti_0)" = 1 ] && [ "$(json_field betti_1)" = 0 ] &&
  [ "$(json_field edges)" = 780 ] && grep -Eq -- "$whole_cloud" "$tmp/err"; then
  pass "huge radius: betti on 40 points gives the complete graph (780 edges), betti_1 = 0, a warning"
else
  fail "huge radius: betti" "rc $rc: $(tail -n 1 "$tmp/out" | head -c 300) $(head -c 300 "$tmp/err")"
fi
expect_detect "huge radius: detect finds no loop" "(loops or boundary) and 'loops %s' % loops" \
  detect "$in/small_circle.xyz" --radius 1e9 -q --out "$in/d_huge"
if grep -Eq -- "$whole_cloud" "$tmp/err"; then pass "huge radius: detect warns"; else fail "huge radius: detect warning" "$(head -c 300 "$tmp/err")"; fi
# ... and on a cloud of 1400 points it is refused (see "radius huge").
expect_error "huge radius: detect refused on $n points" "--radius 1e\+09 would put about [0-9]+ points in each neighbourhood" \
  detect "$good" --radius 1e9 --out "$in/d_huge2"

# ---------------------------------------------------------------- --max-memory
# The budget holds the whole process: what it takes after reading (program and cloud; a little
# different from run to run, and larger in a sanitizer build) comes first, then the estimate.
expect_error "--max-memory 1k: refused, naming what the program and the cloud take" \
  "the program and the cloud of $medium_n points already take [0-9.]+ MB, the memory budget is 1 kB \(--max-memory\)$" \
  detect "$in/medium.ply" --max-memory 1k --out "$in/d_memory"
taken=$(grep -o 'already take [0-9.]* MB' "$tmp/err" | grep -o '[0-9.]*')
# more_than_taken MB: that many MB above what the program and the cloud take, in bytes.
more_than_taken() { python3 -c 'import sys; print(int((float(sys.argv[1]) + float(sys.argv[2])) * 1e6))' "$taken" "$1"; }
# On medium.ply betti (k = 12) needs about 10.6 MB more for the k nearest alone, 13.8 MB more
# at the default radius; detect (k = 24) about 11.6 MB more for the k nearest.
expect_error "--max-memory: the default radius refused, a smaller one named" \
  "the default radius \(2.5 x spacing, about [0-9.]+\) would need about [0-9.]+ MB for an estimated [0-9.e+]+ edges, more than the memory budget of [0-9.]+ MB \(--max-memory\); a --radius up to about [0-9.]+ fits$" \
  betti "$in/medium.ply" --k 12 --max-memory "$(more_than_taken 12.2)"
named=$(grep -o 'up to about [0-9.]*' "$tmp/err" | grep -o '[0-9.]*$')
# Half a MB more: what the program takes varies by that much between runs. The estimate accepts
# the radius named; in a sanitizer build (whose allocations are larger than the estimate counts)
# the guard may then stop the run.
run betti "$in/medium.ply" --k 12 --radius "$named" --max-memory "$(more_than_taken 12.7)" -q
if [ "$rc" -eq 0 ] || { [ "$rc" -eq 2 ] && grep -q "the run grew past the memory budget" "$tmp/err"; }; then
  pass "--max-memory: the estimate accepts the radius named"
else
  fail "--max-memory: the radius named" "rc $rc: $(head -c 300 "$tmp/err")"
fi
expect_error "--max-memory: detect refuses k 24" "--k 24: the k nearest neighbours alone would need about [0-9.]+ MB .*; use a smaller --k" \
  detect "$in/medium.ply" --max-memory "$(more_than_taken 10)" --out "$in/d_memory2"
expect_error "--max-memory: cycles" "memory budget (of|is) [0-9.]+ [kM]B \(--max-memory\)" cycles "$good" --max-memory 1000kB --out "$in/d_memory.txt"
# A run that outgrows its estimate is stopped at the budget. The estimate foresees the stages
# of the clouds here (it is above their peaks); HOLES3D_TEST_ESTIMATE_SCALE shrinks it tenfold,
# as a cloud it misjudges would, so the run starts under a budget below its peak.
run generate plane_holes --points 16000 --out "$in/random_plane.ply" -q
run detect "$in/random_plane.ply" --max-memory 1k --out "$in/d_guard/sub"
taken=$(grep -o 'already take [0-9.]* MB' "$tmp/err" | grep -o '[0-9.]*')
export HOLES3D_TEST_ESTIMATE_SCALE=0.1
expect_error "--max-memory: a run growing past the budget is stopped" \
  "the run grew past the memory budget of [0-9.]+ MB \(--max-memory\), to [0-9.]+ MB resident, and was stopped" \
  detect "$in/random_plane.ply" -q --max-memory "$(more_than_taken 5)" --out "$in/d_guard/sub"
unset HOLES3D_TEST_ESTIMATE_SCALE
if [ ! -e "$in/d_guard" ]; then pass "--max-memory: a stopped run leaves no directory"; else fail "--max-memory: a stopped run" "left $(ls -R "$in/d_guard")"; fi
expect_error "--max-memory 0" "--max-memory: expected a positive number of bytes such as 8G, 500M or 2e9, got '0'" \
  betti "$good" --max-memory 0
expect_error "--max-memory abc" "--max-memory: expected a positive number of bytes such as 8G, 500M or 2e9, got '4X'" \
  betti "$good" --max-memory 4X
run betti "$good" --max-memory 8GB -q
if [ "$rc" -eq 0 ] && [ "$(json_result)" = "$reference" ]; then pass "--max-memory 8GB: same result"; else fail "--max-memory 8GB" "rc $rc: $(head -c 300 "$tmp/err")"; fi

# ---------------------------------------------------------------- determinism
# detect writes the same bytes with 1, 2 and 4 threads, run twice each; report.json differs only
# in its timings, thread count and output path.
report_without_run() {
  python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
for key in ("seconds", "threads", "out"):
    d.pop(key)
print(json.dumps(d, sort_keys=True))' "$1"
}
same=yes
for run_id in 1a 1b 2a 2b 4a 4b; do
  run detect "$in/medium.ply" --threads "${run_id%?}" -q --out "$in/threads/$run_id"
  [ "$rc" -eq 0 ] || same="no: run $run_id exit code $rc: $(head -c 300 "$tmp/err")"
done
if [ "$same" = yes ]; then
  for run_id in 1b 2a 2b 4a 4b; do
    for file in boundary.txt loops.txt points.ply; do
      cmp -s "$in/threads/1a/$file" "$in/threads/$run_id/$file" || same="no: $file of run $run_id differs"
    done
    [ "$(report_without_run "$in/threads/1a/report.json")" = "$(report_without_run "$in/threads/$run_id/report.json")" ] ||
      same="no: report.json of run $run_id differs"
  done
  [ "$(check_loops "$in/threads/1a" "len(loops) != 4 and 'loops %s' % len(loops)")" = ok ] || same="no: not 4 loops"
fi
if [ "$same" = yes ]; then pass "detect: same bytes with --threads 1, 2, 4, twice each"; else fail "detect: determinism" "$same"; fi

# ---------------------------------------------------------------- interruption
# SIGINT or SIGTERM during detect or cycles: exit status 130 or 143, "interrupted", and neither
# output nor temporary left (a directory the run created is removed, an existing one emptied).
python3 - "$in/big.ply" <<'PY'
import random, struct, sys
r = random.Random(7)
pts = [(i + 0.2 * r.uniform(-1, 1), j + 0.2 * r.uniform(-1, 1), 0.0) for i in range(400) for j in range(400)]
head = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n" % len(pts)).encode()
open(sys.argv[1], "wb").write(head + b"".join(struct.pack("<3f", *p) for p in pts))
PY
mkdir -p "$in/interrupt/existing"
# interrupt NAME SIGNAL STATUS WATCHED_DIR ARGS...: starts the run, waits until its temporaries
# are in WATCHED_DIR (the run is under way) and half a second more, sends SIGNAL.
interrupt() {
  local name=$1 signal=$2 status=$3 watched=$4
  shift 4
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err" &
  local pid=$! i
  for i in $(seq 200); do
    ls "$watched"/*.tmp-* >/dev/null 2>&1 && break
    sleep 0.05
  done
  sleep 0.5
  kill "-$signal" "$pid"
  wait "$pid"
  rc=$?
  if [ "$rc" -ne "$status" ]; then
    fail "$name" "exit status $rc, expected $status (0: the run ended before the signal): $(head -c 300 "$tmp/err")"
  elif [ "$(tail -n 1 "$tmp/err")" != "holes3d: interrupted" ]; then
    fail "$name" "stderr: $(head -c 300 "$tmp/err")"
  else
    pass "$name"
  fi
}
interrupt "detect: SIGINT" INT 130 "$in/interrupt/new/sub" detect "$in/big.ply" -q --out "$in/interrupt/new/sub"
if [ ! -e "$in/interrupt/new" ]; then pass "detect: SIGINT removes the directories it created"; else fail "detect: SIGINT" "left $(ls -R "$in/interrupt/new")"; fi
interrupt "detect: SIGTERM" TERM 143 "$in/interrupt/existing" detect "$in/big.ply" -q --out "$in/interrupt/existing"
if [ -d "$in/interrupt/existing" ] && [ -z "$(ls -A "$in/interrupt/existing")" ]; then
  pass "detect: SIGTERM leaves an existing directory empty"
else
  fail "detect: SIGTERM" "left $(ls -A "$in/interrupt/existing")"
fi
interrupt "cycles: SIGINT" INT 130 "$in/interrupt" cycles "$in/big.ply" -q --out "$in/interrupt/cycles.txt"
if [ -z "$(ls "$in/interrupt" | grep cycles)" ]; then pass "cycles: SIGINT leaves no file"; else fail "cycles: SIGINT" "left $(ls "$in/interrupt")"; fi

# ---------------------------------------------------------------- faults while writing
# A write that fails (file-size limit, full disk) ends the run with exit 2 and its message; it
# leaves no temporary, removes the directories it created, and an earlier result stays as it was.
mkdir -p "$in/fault"
run detect "$good" -q --out "$in/fault/earlier"
cp -r "$in/fault/earlier" "$in/fault/earlier.copy"
# expect_write_failure NAME PATTERN DIR CREATED: rc, stderr, stdout of the run just made; DIR
# holds the earlier result unchanged, or, when CREATED, does not exist.
expect_write_failure() {
  local name=$1 pattern=$2 dir=$3 created=$4
  if [ "$rc" -ne 2 ] || ! grep -Eq -- "$pattern" "$tmp/err" || [ -s "$tmp/out" ]; then
    fail "$name" "exit code $rc (2 expected): $(head -c 300 "$tmp/err")"
  elif [ "$created" = created ] && [ -e "$dir" ]; then
    fail "$name" "left $(ls -R "$dir" 2>&1 | head -c 300)"
  elif [ "$created" != created ] && ! diff -r "$in/fault/earlier.copy" "$dir" >/dev/null; then
    fail "$name" "the earlier result changed: $(ls -A "$dir")"
  else
    pass "$name"
  fi
}
# ulimit -f counts 1024-byte blocks: report.json and points.ply of $medium_n points are larger.
(ulimit -f 40 && exec "$bin" detect "$in/medium.ply" -q --out "$in/fault/earlier") >"$tmp/out" 2>"$tmp/err"
rc=$?
expect_write_failure "detect: ulimit -f 40 keeps the earlier result" "$in/fault/earlier/(report.json|points.ply): write failed: File too large$" "$in/fault/earlier" kept
(ulimit -f 40 && exec "$bin" detect "$in/medium.ply" -q --out "$in/fault/new/sub") >"$tmp/out" 2>"$tmp/err"
rc=$?
expect_write_failure "detect: ulimit -f 40 removes the directories it created" "File too large" "$in/fault/new" created
# A full disk: a small tmpfs in a private mount namespace (root, or an unprivileged user
# namespace), holding a copy of the earlier result and a file filling the rest; where no tmpfs
# can be mounted the case is reported as skipped.
# small_disk MOUNT_POINT COMMAND...: runs COMMAND with the full tmpfs on MOUNT_POINT.
# The runs below check their directory inside the namespace: rc + 100 when it is wrong.
small_disk() {
  local namespace=(unshare --mount)
  [ "$(id -u)" -eq 0 ] || namespace=(unshare --mount --map-root-user)
  "${namespace[@]}" sh -c 'm=$1; shift; mount -t tmpfs -o size=1m holes3d-test "$m" || exit 99
    cp -r "$0" "$m/earlier" || exit 99
    dd if=/dev/zero of="$m/filler" bs=4096 2>/dev/null
    exec "$@"' "$in/fault/earlier.copy" "$@"
}
mkdir -p "$in/fault/disk"
if small_disk "$in/fault/disk" true >/dev/null 2>&1; then
  small_disk "$in/fault/disk" sh -c '"$0" detect "$1" -q --out "$2/earlier" >"$3/out" 2>"$3/err"; rc=$?; diff -r "$4" "$2/earlier" >/dev/null || rc=$((rc + 100)); exit "$rc"' \
    "$bin" "$in/medium.ply" "$in/fault/disk" "$tmp" "$in/fault/earlier.copy"
  rc=$?
  expect_write_failure "detect: full disk keeps the earlier result" "write failed: No space left on device" "$in/fault/earlier" kept
  small_disk "$in/fault/disk" sh -c '"$0" detect "$1" -q --out "$2/new/sub" >"$3/out" 2>"$3/err"; rc=$?; [ -e "$2/new" ] && rc=$((rc + 100)); exit "$rc"' \
    "$bin" "$in/medium.ply" "$in/fault/disk" "$tmp"
  rc=$?
  expect_write_failure "detect: full disk removes the directories it created" "No space left on device" "$in/fault/none" created
else
  echo "SKIP detect: full disk: no tmpfs can be mounted here (needs root or user namespaces)"
fi

# ---------------------------------------------------------------- concurrent runs
# Two runs writing one directory never mix their files: a second run is refused at once (exit 2,
# the directory untouched) while the first holds it; the first lands whole.
"$bin" detect "$in/medium.ply" -q --out "$in/race/held" >"$tmp/out_first" 2>"$tmp/err_first" &
first=$!
for i in $(seq 400); do
  ls "$in/race/held"/*.tmp-* >/dev/null 2>&1 && break
  sleep 0.02
done
expect_error "detect: a second run into a directory being written is refused" \
  "$in/race/held: another holes3d run is writing into this directory" detect "$good" -q --out "$in/race/held"
wait "$first"
rc=$?
check=$(check_detect_dir "$in/race/held" "$medium_n" "$(tail -n 1 "$tmp/out_first")")
if [ "$rc" -eq 0 ] && [ "$check" = ok ]; then pass "detect: the first run lands whole"; else fail "detect: the first run" "rc $rc: $check $(head -c 300 "$tmp/err_first")"; fi
# Started together, round after round: each run lands whole or is refused; the directory always
# holds one run's complete set.
race=ok
for round in 1 2 3 4; do
  "$bin" detect "$good" -q --out "$in/race/together" >"$tmp/out_a" 2>"$tmp/err_a" &
  a=$!
  "$bin" detect "$in/two_clusters.ply" -q --out "$in/race/together" >"$tmp/out_b" 2>"$tmp/err_b" &
  b=$!
  wait "$a"; rc_a=$?
  wait "$b"; rc_b=$?
  for who in a b; do
    rc_who=$([ $who = a ] && echo $rc_a || echo $rc_b)
    if [ "$rc_who" -ne 0 ] && { [ "$rc_who" -ne 2 ] || ! grep -q "another holes3d run is writing" "$tmp/err_$who"; }; then
      race="round $round: run $who exit code $rc_who: $(head -c 200 "$tmp/err_$who")"
    fi
  done
  cloud=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["cloud"])' "$in/race/together/report.json" 2>/dev/null)
  if [ "$cloud" = "$good" ]; then
    check=$(check_detect_dir "$in/race/together" "$n" "$(tail -n 1 "$tmp/out_a")")
  else
    check=$(check_detect_dir "$in/race/together" "$((2 * n))" "$(tail -n 1 "$tmp/out_b")")
  fi
  [ "$check" = ok ] || race="round $round: $check"
done
if [ "$race" = ok ]; then pass "detect: runs started together never mix their files"; else fail "detect: concurrent runs" "$race"; fi

run --help
if [ "$rc" -eq 0 ] && grep -q betti "$tmp/out" && grep -q cycles "$tmp/out" && grep -q detect "$tmp/out"; then pass "--help"; else fail "--help" "rc $rc"; fi
run detect --help
if [ "$rc" -eq 0 ] && grep -q -- --out "$tmp/out" && grep -q -- --method "$tmp/out" &&
  grep -q -- --boundary "$tmp/out" && grep -q -- --threshold "$tmp/out" && grep -q loops.txt "$tmp/out"; then
  pass "detect --help"
else
  fail "detect --help" "rc $rc"
fi
run betti --help
if [ "$rc" -eq 0 ] && grep -q -- --radius "$tmp/out" && grep -q -- --threads "$tmp/out"; then pass "betti --help"; else fail "betti --help" "rc $rc"; fi
run cycles --help
if [ "$rc" -eq 0 ] && grep -q -- --out "$tmp/out"; then pass "cycles --help"; else fail "cycles --help" "rc $rc"; fi
run --version
if [ "$rc" -eq 0 ] && grep -Eq '^holes3d [0-9]+\.[0-9]+\.[0-9]+' "$tmp/out"; then pass "--version"; else fail "--version" "rc $rc: $(cat "$tmp/out")"; fi

if [ -n "$data_dir" ]; then
  run betti "$data_dir/plane_holes.ply"
  if [ "$rc" -eq 0 ] && [ "$(json_field betti_0)" = 1 ] && [ "$(json_field betti_1)" = 3 ]; then
    pass "bundled example: betti_0 = 1, betti_1 = 3"
  else
    fail "bundled example" "rc $rc: $(tail -n 1 "$tmp/out") $(head -c 300 "$tmp/err")"
  fi
  cp "$data_dir/plane_holes.ply" "$in/plane_holes.ply"
  run detect "$in/plane_holes.ply"
  if [ "$rc" -ne 0 ]; then
    fail "bundled example: detect" "rc $rc: $(head -c 300 "$tmp/err")"
  else
    check=$(check_detect_dir "$in/plane_holes.holes" 7445 "$(tail -n 1 "$tmp/out")" 4)
    if [ "$check" = ok ] && [ "$(json_field holes)" -ge 3 ]; then
      pass "bundled example: detect finds at least 4 loops, 3 of them holes"
    else
      fail "bundled example: detect" "$check $(tail -n 1 "$tmp/out")"
    fi
  fi
fi

# --- A scan whose border breaks where the plate's silhouette grazes the view: the border's
# chains come out as open outer borders, after the loops, and every file agrees on them.
run generate plate_drilled_scan --seed 11 --view-angle 25 --out "$in/grazing.ply" -q
run detect "$in/grazing.ply" --out "$in/grazing.holes"
if [ "$rc" -ne 0 ]; then
  fail "detect: open outer borders" "rc $rc: $(head -c 300 "$tmp/err")"
else
  check=$(check_detect_dir "$in/grazing.holes" 12000 "$(tail -n 1 "$tmp/out")" 2)
  if [ "$check" = ok ] && [ "$(json_field open_outer_borders)" -ge 1 ] &&
    grep -q '"open":true' "$in/grazing.holes/view.html"; then
    pass "detect: a broken border is listed as open outer borders, in every file"
  else
    fail "detect: open outer borders" "$check $(tail -n 1 "$tmp/out")"
  fi
fi

# --- generate: the same arguments write the same bytes; the ground truth fits the cloud.
gen=$tmp/gen
mkdir "$gen"
run generate plate_drilled_scan --points 1500 --seed 5 --out "$gen/a.ply"
if [ "$rc" -eq 0 ] && [ "$(json_field points)" = 1500 ] && [ -s "$gen/a.normals.ply" ] && [ -s "$gen/a.gt.json" ]; then
  pass "generate writes the cloud, the normals and the ground truth"
else
  fail "generate" "rc $rc: $(head -c 300 "$tmp/err")"
fi
run generate plate_drilled_scan --points 1500 --seed 5 --out "$gen/b.ply"
if cmp -s "$gen/a.ply" "$gen/b.ply" && cmp -s "$gen/a.normals.ply" "$gen/b.normals.ply" &&
  [ "$(sed 's/"b\./"a./g; s/"name":"b"/"name":"a"/' "$gen/b.gt.json")" = "$(cat "$gen/a.gt.json")" ]; then
  pass "generate: the same seed gives the same bytes"
else
  fail "generate: the same seed gives the same bytes" "files differ"
fi
run generate plate_drilled_scan --points 1500 --seed 6 --out "$gen/c.ply"
if [ "$rc" -eq 0 ] && ! cmp -s "$gen/a.ply" "$gen/c.ply"; then pass "generate: another seed, another cloud"; else fail "generate: another seed" "rc $rc or same bytes"; fi
gt_check=$(python3 - "$gen/a.ply" "$gen/a.gt.json" <<'PYEOF'
import json, sys
data = open(sys.argv[1], "rb").read()
header = data[:data.index(b"end_header\n")].decode()
count = int(header.split("element vertex ")[1].split()[0])
gt = json.load(open(sys.argv[2]))
rims = [i for h in gt["holes"] for i in h["rim"]]
labels = gt["boundary_labels"]
ok = (gt["format"] == "holebench-gt/1" and gt["n_points"] == count == len(labels)
      and len(data) - len(header) - len("end_header\n") == 12 * count
      and all(0 <= i < count for i in rims) and len(rims) == len(set(rims))
      and [h["type"] for h in gt["holes"]] == ["outer", "physical", "surface"]
      and all(labels[i] == h["id"] for h in gt["holes"] for i in h["rim"]))
print("ok" if ok else "bad")
PYEOF
)
if [ "$gt_check" = ok ]; then pass "generate: the ground truth fits the cloud"; else fail "generate: ground truth" "$gt_check"; fi
expect_error "generate: unknown kind lists the kinds" "KIND: must be one of plane_holes.*thick_pipe; got 'cube'" generate cube --out "$gen/d.ply"
expect_error "generate: too few points" "--points: must be between 500 and" generate pipe --points 10 --out "$gen/d.ply"
expect_error "generate: too many points" "--points: must be between 500 and" generate pipe --points 20000000 --out "$gen/d.ply"
expect_error "generate: negative noise" "--noise: must be between 0 and 1" generate pipe --noise -0.5 --out "$gen/d.ply"
expect_error "generate: bad seed" "--seed: must be an integer >= 0" generate pipe --seed x --out "$gen/d.ply"
expect_error "generate: --out must be a .ply" "--out: must name a FILE.ply" generate pipe --out "$gen/d.txt"
expect_error "generate: unwritable --out" "cannot create the output file" generate pipe --out "$gen/missing/d.ply"
expect_error "generate: an option the kind does not take" "--view-angle: applies to the scans" generate pipe --view-angle 10 --out "$gen/d.ply"
expect_error "generate: scan lines need a sensor" "--sampling: scanlines applies to the scans" generate mug --sampling scanlines --out "$gen/d.ply"
expect_error "generate: unknown sampling" "--sampling: must be one of uniform, grid, scanlines" generate pipe --sampling poisson --out "$gen/d.ply"
expect_error "generate: view angle out of range" "--view-angle: must be between 0 and 55 degrees for torus_scan, got 70" generate torus_scan --view-angle 70 --out "$gen/d.ply"
expect_error "generate: view angle not a number" "--view-angle: 'x' is not a number" generate torus_scan --view-angle x --out "$gen/d.ply"
expect_error "generate: sensor inside the object" "--perspective: must be between 2 and 1000" generate torus_scan --perspective 0.5 --out "$gen/d.ply"
expect_error "generate: bend out of range" "--bend: must be between 0 and 180 degrees" generate bent_pipe --bend 200 --out "$gen/d.ply"
expect_error "generate: holes that do not fit" "--holes: 40 small holes do not fit" generate plate_drilled_scan --points 500 --holes 40 --out "$gen/d.ply"
expect_error "generate: a grazing limit across the plate's side" "--view-angle: the grazing limit of this sensor crosses" generate plate_drilled_scan --view-angle 28.5 --perspective 2 --out "$gen/d.ply"
if [ -z "$(ls "$gen" | grep -v '^[abc]\.')" ]; then pass "generate: failed runs leave no files"; else fail "generate: failed runs leave files" "$(ls "$gen")"; fi
# Scan lines, a pinhole, shape options: the same arguments write the same bytes, and the ground
# truth records the options.
for copy in e f; do
  run generate torus_scan --sampling scanlines --view-angle 45 --perspective 3 --points 2000 --seed 2 --out "$gen/$copy.ply"
done
if [ "$rc" -eq 0 ] && cmp -s "$gen/e.ply" "$gen/f.ply" && grep -q '"generator":"holes3d generate torus_scan --sampling scanlines --view-angle 45 --perspective 3"' "$gen/f.gt.json"; then
  pass "generate: scan lines and a pinhole, reproducible and recorded"
else
  fail "generate: scan lines and a pinhole" "rc $rc or files differ or generator missing"
fi
if [ -n "$data_dir" ]; then
  # The bundled generated examples (commands in data/README.md) are reproducible byte for byte.
  for kind in plate_drilled_scan torus_full; do
    run generate "$kind" --points 4000 --seed 1 --out "$gen/$kind.ply"
    if [ "$rc" -eq 0 ] && cmp -s "$gen/$kind.ply" "$data_dir/$kind.ply" &&
      cmp -s "$gen/$kind.normals.ply" "$data_dir/$kind.normals.ply" &&
      cmp -s "$gen/$kind.gt.json" "$data_dir/$kind.gt.json"; then
      pass "generate: data/$kind is reproducible"
    else
      fail "generate: data/$kind is reproducible" "rc $rc or files differ"
    fi
  done
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

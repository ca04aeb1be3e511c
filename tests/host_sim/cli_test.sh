#!/usr/bin/env bash
# Command-line tests of nsnt-sim, one case per ctest entry: cli_test.sh CASE.
# Environment (set by CMakeLists.txt): NSNT_SIM (the binary), NSNT_SOURCE_DIR,
# NSNT_BAD_DIR (bad scenario files), NSNT_WORK_DIR (scratch), NSNT_PYTHON3.
set -u
fail() { echo "FAIL: $*" >&2; exit 1; }
ea="$NSNT_SOURCE_DIR/scenarios/EA.yaml"
work="$NSNT_WORK_DIR/$1"
rm -rf "$work" && mkdir -p "$work"

# Runs nsnt-sim with the given arguments; sets rc, and out/err file paths.
sim() { "$NSNT_SIM" "$@" >"$work/out" 2>"$work/err"; rc=$?; }

case "$1" in
help)
    for flag in --help -h; do
        sim $flag
        [ "$rc" -eq 0 ] || fail "$flag exited $rc"
        head -n 1 "$work/out" | grep -q "^usage: nsnt-sim SCENARIO.yaml \[--ideal\] \[--core float|fixed\] \[--seed N\]" ||
            fail "$flag does not open with the synopsis: $(head -n 3 "$work/out")"
        ! grep -q "REQUIRED" "$work/out" || fail "$flag marks an argument REQUIRED"
        grep -q "it the run is realistic" "$work/out" || fail "$flag does not say what realistic means"
        grep -q "exit status: 0 the run completed" "$work/out" || fail "$flag does not give the exit statuses"
    done
    # docs/scenarios.md shows the same synopsis (compared with runs of spaces and line breaks as one space).
    synopsis=$(sed -n '/^usage:/,/^$/p' "$work/out" | sed 's/^usage: //' | tr -s ' \n' ' ' | sed 's/ $//')
    documented=$(sed -n '/^nsnt-sim SCENARIO.yaml/,/^```/p' "$NSNT_SOURCE_DIR/docs/scenarios.md" | grep -v '^```' |
        tr -s ' \n' ' ' | sed 's/ $//')
    [ -n "$synopsis" ] && [ "$synopsis" = "$documented" ] ||
        fail "--help synopsis '$synopsis' differs from docs/scenarios.md '$documented'"
    ;;
bad_args)
    for args in "" "--frobnicate $ea" "$ea --duration" "$ea --duration abc" "$ea --duration -3" \
                "$ea --duration nan" "$ea $ea" "$ea --out" "$ea --seed" "$ea --seed -1" "$ea --seed 1.5" \
                "$ea --seed=abc" "$ea --seed 9007199254740993"; do
        # shellcheck disable=SC2086
        sim $args
        [ "$rc" -eq 2 ] || fail "'$args' exited $rc, want 2"
        [ -s "$work/err" ] || fail "'$args' gave no message"
    done
    # The message names the culprit.
    sim "$ea" --frobnicate
    grep -q "unknown option '--frobnicate'" "$work/err" || fail "unknown option: $(cat "$work/err")"
    sim "$ea" --seed=1.5
    [ "$rc" -eq 2 ] || fail "--seed=1.5 exited $rc, want 2"
    grep -q -- "--seed: must be a whole number in \[0, 9007199254740992\], got '1.5'" "$work/err" ||
        fail "bad --seed: $(cat "$work/err")"
    sim "$ea" --duration x
    [ "$rc" -eq 2 ] || fail "--duration x exited $rc, want 2"
    grep -q -- "--duration: expected a number, got 'x'" "$work/err" || fail "bad --duration: $(cat "$work/err")"
    # CLI11's own failures, in plain sentences that name the option.
    sim "$ea" --duration
    [ "$(cat "$work/err")" = "nsnt-sim: --duration needs a value (S)" ] || fail "--duration: $(cat "$work/err")"
    sim "$ea" --lcm-log a.lcm --lcm-log b.lcm
    [ "$(cat "$work/err")" = "nsnt-sim: --lcm-log given twice ('a.lcm', 'b.lcm'), at most once" ] ||
        fail "--lcm-log twice: $(cat "$work/err")"
    sim "$ea" --quiet=1
    [ "$(cat "$work/err")" = "nsnt-sim: --quiet takes no value" ] || fail "--quiet=1: $(cat "$work/err")"
    ;;
option_forms)
    # --x=value and --x value are the same run; so are option orders.
    sim "$ea" --duration=2 --seed=3 --out="$work/a" --quiet
    [ "$rc" -eq 0 ] || fail "--x=value exited $rc: $(cat "$work/err")"
    sim --quiet --out "$work/b" --seed 3 --duration 2 "$ea"
    [ "$rc" -eq 0 ] || fail "--x value exited $rc: $(cat "$work/err")"
    cmp -s "$work/a/trace.csv" "$work/b/trace.csv" || fail "the two forms gave different traces"
    grep -q '"seed": 3' "$work/b/summary.json" || fail "--seed 3 not in the summary"
    rows=$(($(wc -l <"$work/b/trace.csv") - 1))
    [ "$rows" -eq 200 ] || fail "--duration 2: $rows rows, want 200"
    ;;
lcm_forms)
    # memq:// stays in the process; a build without LCM says so (exit 2) and is skipped.
    sim "$ea" --ideal --duration 0.2 --lcm memq:// --quiet
    if [ "$rc" -eq 2 ] && grep -q "LCM" "$work/err"; then
        echo "SKIPPED: $(cat "$work/err")"; exit 77
    fi
    [ "$rc" -eq 0 ] || fail "--lcm memq:// exited $rc: $(cat "$work/err")"
    sim "$ea" --ideal --duration 0.2 --lcm=memq:// --lcm-log "$work/a.lcm" --quiet
    [ "$rc" -eq 0 ] || fail "--lcm=memq:// --lcm-log exited $rc: $(cat "$work/err")"
    [ -s "$work/a.lcm" ] || fail "--lcm-log wrote no log"
    # A URL-less --lcm never takes the next argument unless it is a URL.
    sim --ideal --duration 0.2 --lcm=memq:// --lcm-log "$work/b.lcm" "$ea" --quiet
    [ "$rc" -eq 0 ] || fail "scenario after the options exited $rc: $(cat "$work/err")"
    sim "$ea" --lcm=tcp://x --quiet
    [ "$rc" -eq 2 ] || fail "--lcm=tcp://x exited $rc, want 2"
    grep -q -- "--lcm: 'tcp://x' is not an LCM URL" "$work/err" || fail "bad URL: $(cat "$work/err")"
    ;;
set_edits)
    # --set of a nested key, of a list element and of a whole list is the same
    # run as the same edit in the file; each run differs from the unedited one.
    sim "$ea" --ideal --duration 2 --quiet --out "$work/plain"
    [ "$rc" -eq 0 ] || fail "plain run exited $rc: $(cat "$work/err")"
    sed 's/k0: 90.0/k0: 50/' "$ea" >"$work/k0.yaml"
    sed 's/Lh: 0.032/Lh: 0.02/' "$ea" >"$work/lh.yaml"
    sed 's/beta: \[0.0, 0.0, 0.0\]/beta: [0.1, 0.0, -0.1]/' "$ea" >"$work/beta.yaml"
    for edit in "k0 controller.outer_loop.k0=50" "lh vehicle.trailers[2].Lh=0.02" "beta initial.beta=[0.1, 0.0, -0.1]"; do
        name=${edit%% *} setting=${edit#* }
        ! cmp -s "$ea" "$work/$name.yaml" || fail "$name: sed made no edit"
        sim "$work/$name.yaml" --ideal --duration 2 --quiet --out "$work/file_$name"
        [ "$rc" -eq 0 ] || fail "$name.yaml exited $rc: $(cat "$work/err")"
        sim "$ea" --ideal --duration 2 --quiet --out "$work/set_$name" --set "$setting"
        [ "$rc" -eq 0 ] || fail "--set $setting exited $rc: $(cat "$work/err")"
        cmp -s "$work/file_$name/trace.csv" "$work/set_$name/trace.csv" ||
            fail "--set $setting: the trace differs from the edited file's"
        ! cmp -s "$work/plain/trace.csv" "$work/set_$name/trace.csv" || fail "--set $setting changed nothing"
    done
    # Realistic: a sensor setting, and faults=[] (the file has none: a new key).
    sed 's/camera: {rate_hz: 25.0,/camera: {rate_hz: 20,/' "$ea" >"$work/cam.yaml"
    sim "$work/cam.yaml" --duration 2 --quiet --out "$work/file_cam"
    [ "$rc" -eq 0 ] || fail "cam.yaml exited $rc: $(cat "$work/err")"
    sim "$ea" --duration 2 --quiet --out "$work/set_cam" --set sensors.camera.rate_hz=20 --set 'faults=[]'
    [ "$rc" -eq 0 ] || fail "--set sensors.camera.rate_hz=20 exited $rc: $(cat "$work/err")"
    cmp -s "$work/file_cam/trace.csv" "$work/set_cam/trace.csv" || fail "--set of the camera rate differs from the file's"
    # A later --set of the same key wins.
    sim "$ea" --ideal --duration 2 --quiet --out "$work/twice" --set controller.outer_loop.k0=70 \
        --set controller.outer_loop.k0=50
    cmp -s "$work/file_k0/trace.csv" "$work/twice/trace.csv" || fail "the last of two --set did not win"
    ;;
set_refused)
    # Each refused with exit status 2 and a message naming the --set and the key.
    check_refused() {
        want=$1; shift
        sim "$ea" --ideal --duration 1 --quiet "$@"
        [ "$rc" -eq 2 ] || fail "$* exited $rc, want 2: $(cat "$work/err")"
        case "$(cat "$work/err")" in
        "nsnt-sim: $want"*) ;;
        *) fail "$*: got '$(cat "$work/err")', want it to open with 'nsnt-sim: $want'" ;;
        esac
    }
    check_refused "--set controller.outer_loop.k9=1: controller.outer_loop.k9: unknown key for law samson (allowed: " \
        --set controller.outer_loop.k9=1
    check_refused "--set vehicle.colour.red=1: vehicle.colour: unknown key (allowed: trailers, tractor)" \
        --set vehicle.colour.red=1
    check_refused "--set vehicle.trailers[3].Lh=0.02: vehicle.trailers[3].Lh: index 3 out of range: vehicle.trailers has 3 entries (0..2)" \
        --set 'vehicle.trailers[3].Lh=0.02'
    check_refused "--set controller.outer_loop.k0=fast: controller.outer_loop.k0: expected a number, got 'fast'" \
        --set controller.outer_loop.k0=fast
    check_refused "--set vehicle.trailers.L=1: vehicle.trailers.L: vehicle.trailers is a list, not a map with key 'L'" \
        --set vehicle.trailers.L=1
    check_refused "--set duration[0]=1: duration[0]: duration is '120.0', not a list" --set 'duration[0]=1'
    check_refused "--set needs KEY=VALUE, got 'duration'" --set duration
    check_refused "--set vehicle..L=1: an empty key name in 'vehicle..L'" --set vehicle..L=1
    check_refused "--set vehicle.trailers[x].L=1: a list index must be [N] with N a whole number from 0, in 'vehicle.trailers[x].L'" \
        --set 'vehicle.trailers[x].L=1'
    check_refused "--set needs a value (KEY=VALUE)" --set
    # A new key whose value the parser refuses; a value that is not YAML.
    sim "$ea" --ideal --quiet --set 'initial.beta=[0.1]'
    [ "$rc" -eq 2 ] || fail "initial.beta=[0.1] exited $rc"
    grep -qF -- "--set initial.beta=[0.1]: initial.beta: has 1 entries" "$work/err" || fail "beta: $(cat "$work/err")"
    sim "$ea" --ideal --quiet --set 'name=[a'
    [ "$rc" -eq 2 ] || fail "name=[a exited $rc"
    grep -qF -- "--set name=[a: name: the value is not valid YAML" "$work/err" || fail "bad YAML: $(cat "$work/err")"
    # A problem the file has stays at its line even with a --set elsewhere.
    sed 's/xi: 1.0/xi: -1/' "$ea" >"$work/xi.yaml"
    sim "$work/xi.yaml" --ideal --quiet --set controller.outer_loop.k0=50
    [ "$rc" -eq 2 ] || fail "xi.yaml exited $rc"
    grep -qF -- "$work/xi.yaml:17: controller.outer_loop.xi:" "$work/err" || fail "xi: $(cat "$work/err")"
    ;;
stdin)
    # "-" reads the scenario from stdin: the same run as from the file.
    sim "$ea" --ideal --duration 2 --quiet --out "$work/file"
    "$NSNT_SIM" - --ideal --duration 2 --quiet --out "$work/stdin" <"$ea" >"$work/out" 2>"$work/err"
    [ "$?" -eq 0 ] || fail "- exited: $(cat "$work/err")"
    cmp -s "$work/file/trace.csv" "$work/stdin/trace.csv" || fail "the trace from stdin differs"
    grep -qF '"file": "<stdin>"' "$work/stdin/summary.json" || fail "summary.json does not name <stdin>"
    echo "name: [" | "$NSNT_SIM" - --quiet >"$work/out" 2>"$work/err"
    [ "$?" -eq 2 ] || fail "bad YAML on stdin did not exit 2"
    grep -qF "<stdin>:2: YAML syntax error" "$work/err" || fail "bad stdin: $(cat "$work/err")"
    ;;
provenance)
    # DIR/scenario.yaml alone (it holds --duration and --seed too) and the mode
    # in summary.json reproduce the run.
    for mode in "" --ideal; do
        sim "$ea" $mode --duration 3 --seed 5 --quiet --out "$work/first$mode" --set 'vehicle.trailers[0].L=0.25'
        [ "$rc" -eq 0 ] || fail "first run $mode exited $rc: $(cat "$work/err")"
        [ -s "$work/first$mode/scenario.yaml" ] || fail "no scenario.yaml"
        sim "$work/first$mode/scenario.yaml" $mode --quiet --out "$work/again$mode"
        [ "$rc" -eq 0 ] || fail "rerun $mode exited $rc: $(cat "$work/err")"
        cmp -s "$work/first$mode/trace.csv" "$work/again$mode/trace.csv" || fail "rerun $mode: the trace differs"
        cmp -s "$work/first$mode/scenario.yaml" "$work/again$mode/scenario.yaml" || fail "rerun $mode: scenario.yaml differs"
    done
    grep -q "L: 0.25" "$work/first/scenario.yaml" || fail "scenario.yaml lacks the --set value"
    [ -n "$NSNT_PYTHON3" ] || { echo "SKIPPED: no python3, summary.json not parsed"; exit 77; }
    "$NSNT_PYTHON3" - "$work/first" "$work/again" <<'PY' || fail "summary.json"
import hashlib, json, sys
first, again = (json.load(open(d + "/summary.json")) for d in sys.argv[1:3])
sha = hashlib.sha256(open(sys.argv[1] + "/scenario.yaml", "rb").read()).hexdigest()
assert first["scenario"]["sha256"] == sha, (first["scenario"], sha)
assert first["scenario"]["resolved"] == "scenario.yaml", first["scenario"]
assert again["scenario"]["sha256"] == sha, again["scenario"]
assert first["seed"] == 5 and first["sensors"]["seed"] == 5, (first["seed"], first["sensors"]["seed"])
assert first["duration_s"] == 3.0 and again["duration_s"] == 3.0, (first["duration_s"], again["duration_s"])
assert first["initial"] == {"beta_rad": [0.0, 0.0, 0.0],
                            "pose_offset": {"theta_rad": 0.1, "x_m": 0.05, "y_m": -0.05}}, first["initial"]
r = first["reference"]
assert r["kind"] == "lissajous" and r["direction"] == "backward" and r["lissajous"]["ax_m"] == 0.4, r
c = first["sensors"]["camera"]
assert c["rate_hz"] == 25.0 and c["jitter_distribution"] == "uniform" and c["outlier_probability"] == 0.002, c
assert first["sensors"]["joint_bits"] == 14 and first["sensors"]["wheel_counts_per_rev"] == 94000, first["sensors"]
assert first["vehicle"]["trailers"][0]["L"] == 0.25, first["vehicle"]
PY
    ;;
scenario_hash)
    # The hash follows the content: an override changes it, comments and layout do not.
    hash_of() { sed -n 's/.*"sha256": "\([0-9a-f]*\)".*/\1/p' "$1/summary.json"; }
    { echo "# a comment the hash ignores"; echo; sed 's/outer_loop: {law: samson, k0: 90.0, xi: 1.0}/outer_loop:\n    law: samson   # the law\n    k0: 90.0\n    xi: 1.0/' "$ea"; echo; } >"$work/reformatted.yaml"
    ! cmp -s "$ea" "$work/reformatted.yaml" || fail "the reformatted copy is the same file"
    for run in "plain $ea" "reformatted $work/reformatted.yaml"; do
        sim "${run#* }" --ideal --duration 0.1 --quiet --no-trace --out "$work/${run%% *}"
        [ "$rc" -eq 0 ] || fail "${run%% *} exited $rc: $(cat "$work/err")"
    done
    sim "$ea" --ideal --duration 0.1 --quiet --no-trace --out "$work/set" --set controller.outer_loop.k0=91
    [ "$rc" -eq 0 ] || fail "--set run exited $rc: $(cat "$work/err")"
    plain=$(hash_of "$work/plain") reformatted=$(hash_of "$work/reformatted") set=$(hash_of "$work/set")
    [ "${#plain}" -eq 64 ] || fail "no SHA-256 in summary.json: '$plain'"
    [ "$plain" = "$reformatted" ] || fail "formatting changed the hash: $plain, $reformatted"
    [ "$plain" != "$set" ] || fail "--set did not change the hash"
    ;;
bad_scenarios)
    n=0
    for f in "$NSNT_BAD_DIR"/*.yaml; do
        sim "$f" --quiet
        # Exactly 2: a crash (signal, 128+n) or an abort must not pass for "bad input".
        [ "$rc" -eq 2 ] || fail "$f exited $rc, want 2: $(cat "$work/err")"
        want=$(sed -n 's/^# expect: //p' "$f" | head -1)
        grep -qF -- "$want" "$work/err" || fail "$f: stderr lacks '$want': $(cat "$work/err")"
        [ -s "$work/out" ] && fail "$f: printed to stdout"
        n=$((n + 1))
    done
    [ "$n" -ge 20 ] || fail "only $n bad scenarios found"
    ;;
missing_file)
    sim "$work/does_not_exist.yaml"
    [ "$rc" -eq 2 ] || fail "exited $rc, want 2"
    grep -q "does_not_exist.yaml: cannot read the file" "$work/err" || fail "message: $(cat "$work/err")"
    ;;
directory)
    # A directory opens as an empty stream on Linux: it must not read as "the file is empty".
    sim "$work" --ideal
    [ "$rc" -eq 2 ] || fail "exited $rc, want 2"
    grep -q "cannot read the file: is a directory" "$work/err" || fail "message: $(cat "$work/err")"
    ;;
special_files)
    # Only a regular file is read: /dev/zero would never end, a FIFO never start.
    sim /dev/zero --ideal
    [ "$rc" -eq 2 ] || fail "/dev/zero exited $rc, want 2"
    grep -qF "/dev/zero: cannot read the file: not a regular file (a character device)" "$work/err" ||
        fail "/dev/zero: $(cat "$work/err")"
    mkfifo "$work/fifo" || fail "mkfifo"
    sim "$work/fifo" --ideal
    [ "$rc" -eq 2 ] || fail "a FIFO exited $rc, want 2"
    grep -qF "fifo: cannot read the file: not a regular file (a FIFO)" "$work/err" || fail "FIFO: $(cat "$work/err")"
    # Over 1 MiB: refused before parsing, naming the file.
    { cat "$ea"; head -c 1048576 /dev/zero | tr '\0' '#'; } >"$work/big.yaml"
    sim "$work/big.yaml" --ideal
    [ "$rc" -eq 2 ] || fail "a 1 MiB + file exited $rc, want 2"
    grep -qF "big.yaml: the file is larger than 1048576 bytes" "$work/err" || fail "big: $(cat "$work/err")"
    ;;
repeated_options)
    # Every option at most once, flags included; the message names it.
    sim "$ea" --seed 1 --seed 2
    [ "$rc" -eq 2 ] || fail "--seed twice exited $rc, want 2"
    [ "$(cat "$work/err")" = "nsnt-sim: --seed given twice ('1', '2'), at most once" ] ||
        fail "--seed twice: $(cat "$work/err")"
    for flag in --ideal --quiet --realtime; do
        sim "$ea" $flag $flag
        [ "$rc" -eq 2 ] || fail "$flag twice exited $rc, want 2"
        [ "$(cat "$work/err")" = "nsnt-sim: $flag given twice, at most once" ] || fail "$flag twice: $(cat "$work/err")"
    done
    sim "$ea" --duration 1 --out "$work/a" --duration 2
    [ "$rc" -eq 2 ] || fail "--duration twice exited $rc, want 2"
    grep -qF -- "--duration given twice" "$work/err" || fail "--duration twice: $(cat "$work/err")"
    ;;
end_of_options)
    # After "--" a word is the scenario, even one that looks like an option.
    cp "$ea" "$work/--lcm"
    (cd "$work" && "$NSNT_SIM" --ideal --duration 0.1 --quiet --out run -- --lcm >out 2>err)
    rc=$?
    [ "$rc" -eq 0 ] || fail "-- --lcm exited $rc: $(cat "$work/err")"
    [ -s "$work/run/trace.csv" ] || fail "-- --lcm wrote no trace"
    cp "$ea" "$work/--quiet"
    (cd "$work" && "$NSNT_SIM" --ideal --duration 0.1 -- --quiet >out 2>err)
    rc=$?
    [ "$rc" -eq 0 ] || fail "-- --quiet exited $rc: $(cat "$work/err")"
    grep -q "verdict" "$work/out" || fail "the file --quiet was taken as the flag"
    ;;
long_values)
    # A long word is quoted cut at 80 characters with "...".
    long=$(head -c 5000 /dev/zero | tr '\0' 'x')
    sim "$ea" "--$long"
    [ "$rc" -eq 2 ] || fail "a long option exited $rc, want 2"
    [ "$(wc -c <"$work/err")" -lt 200 ] || fail "the message echoes the whole word: $(wc -c <"$work/err") bytes"
    grep -qF "...' (try --help)" "$work/err" || fail "long option: $(cat "$work/err")"
    sim "$ea" --seed "$long"
    [ "$rc" -eq 2 ] || fail "a long --seed exited $rc, want 2"
    [ "$(wc -c <"$work/err")" -lt 200 ] || fail "--seed echoes the whole word: $(wc -c <"$work/err") bytes"
    ;;
run_out)
    # An ideal run writes the trace columns of the ideal mode, one row per period.
    sim "$ea" --ideal --duration 2.5 --out "$work/run/nested" --quiet
    [ "$rc" -eq 0 ] || fail "exited $rc: $(cat "$work/err")"
    [ -s "$work/out" ] && fail "--quiet printed a summary"
    trace="$work/run/nested/trace.csv"
    header="t,theta_r,x_r,y_r,theta_N,x_N,y_N,beta_1,beta_2,beta_3,omega_0,v_0,omega_Nr,v_Nr,e_theta,e_x,e_y,e_pos,omega_0_raw,v_0_raw,scale,wheel_right,wheel_left,jackknife,fault"
    [ "$(head -1 "$trace")" = "$header" ] || fail "header: $(head -1 "$trace")"
    rows=$(($(wc -l <"$trace") - 1))
    [ "$rows" -eq 250 ] || fail "$rows rows, want 250"
    cols=$(awk -F, 'NR > 1 && NF != 25 { bad++ } END { print bad + 0 }' "$trace")
    [ "$cols" -eq 0 ] || fail "$cols rows without 25 columns"
    [ "$(sed -n 2p "$trace" | cut -d, -f1)" = "0" ] || fail "first row is not t = 0"
    [ "$(tail -1 "$trace" | cut -d, -f1)" = "2.49" ] || fail "last row is not t = 2.49"
    # 77: ctest reports the case as skipped (SKIP_RETURN_CODE), not as passed.
    [ -n "$NSNT_PYTHON3" ] || { echo "SKIPPED: no python3, summary.json not parsed"; exit 77; }
    "$NSNT_PYTHON3" - "$work/run/nested/summary.json" <<'PY' || fail "summary.json"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["mode"] == "ideal", d["mode"]
assert d["scenario"]["name"] == "EA"
assert d["n_trailers"] == 3 and len(d["max_abs_beta_rad"]) == 3
assert abs(d["duration_s"] - 2.5) < 1e-12 and d["rate_hz"] == 100
assert d["verdict"] in ("converged", "bounded", "poor")
for k in ("position_rms_m", "position_max_m", "position_final_m", "heading_rms_rad", "heading_max_rad",
          "heading_final_rad", "position_rms_steady_m", "position_max_steady_m", "heading_max_steady_rad",
          "steady_from_s"):
    assert isinstance(d["errors"][k], (int, float)), k
assert d["outer_loop"] == {"law": "samson", "k0": 90, "xi": 1}, d["outer_loop"]
assert d["vehicle"]["tractor"]["max_wheel_speed"] == 10
assert d["model"]["trailers"][2]["Lh"] == 0.032
for k in ("events", "periods"):
    assert isinstance(d["jackknife"][k], int)
PY
    ;;
no_trace)
    # --no-trace: the same summary.json as the run with the trace (wall time and
    # real-time factor aside), no trace.csv, and an earlier trace.csv removed.
    for mode in --ideal ""; do
        # shellcheck disable=SC2086
        sim "$ea" $mode --duration 4 --out "$work/full" --quiet
        [ "$rc" -eq 0 ] || fail "full run ($mode) exited $rc: $(cat "$work/err")"
        mkdir -p "$work/none" && echo "an earlier run" >"$work/none/trace.csv"
        # shellcheck disable=SC2086
        sim "$ea" $mode --duration 4 --out "$work/none" --no-trace
        [ "$rc" -eq 0 ] || fail "--no-trace ($mode) exited $rc: $(cat "$work/err")"
        [ -e "$work/none/trace.csv" ] && fail "--no-trace ($mode) left a trace.csv"
        [ -s "$work/none/summary.json" ] || fail "--no-trace ($mode) wrote no summary.json"
        grep -q "files      $work/none/summary.json$" "$work/out" || fail "summary names other files: $(cat "$work/out")"
        for f in full none; do
            grep -v -E '"(wall_time_s|real_time_factor)"' "$work/$f/summary.json" >"$work/$f.stripped"
        done
        [ "$(grep -c -E '"(wall_time_s|real_time_factor)"' "$work/none/summary.json")" -eq 2 ] ||
            fail "--no-trace summary lacks the wall time or the real-time factor"
        cmp -s "$work/full.stripped" "$work/none.stripped" ||
            fail "--no-trace ($mode) changes summary.json: $(diff "$work/full.stripped" "$work/none.stripped" | head -5)"
    done
    # Without --out nothing would be written: refused, naming the option.
    sim "$ea" --ideal --no-trace
    [ "$rc" -eq 2 ] || fail "--no-trace without --out exited $rc, want 2"
    grep -q -- "--no-trace needs --out DIR" "$work/err" || fail "message: $(cat "$work/err")"
    ;;
trace_every)
    # --trace-every K: the header and exactly the rows of the periods 0, K, 2K, ...
    # of the full trace, byte for byte.
    sim "$ea" --duration 3 --out "$work/full" --quiet
    [ "$rc" -eq 0 ] || fail "full run exited $rc: $(cat "$work/err")"
    for k in 1 7 100 299 300 5000; do
        sim "$ea" --duration 3 --out "$work/k$k" --quiet --trace-every "$k"
        [ "$rc" -eq 0 ] || fail "--trace-every $k exited $rc: $(cat "$work/err")"
        # awk: row r of the file (r >= 2) is period r - 2.
        awk -v k="$k" 'NR == 1 || (NR - 2) % k == 0' "$work/full/trace.csv" >"$work/want$k"
        cmp -s "$work/want$k" "$work/k$k/trace.csv" ||
            fail "--trace-every $k: not every ${k}-th row of the full trace ($(wc -l <"$work/k$k/trace.csv") lines)"
    done
    [ "$(wc -l <"$work/k7/trace.csv")" -eq 44 ] || fail "--trace-every 7: $(wc -l <"$work/k7/trace.csv") lines, want 1 + 43"
    # A bad K is refused naming the option and the value; so is K with --no-trace or without --out.
    for k in 0 -3 1.5 abc 2147483648 ""; do
        sim "$ea" --duration 1 --out "$work/bad" --trace-every "$k"
        [ "$rc" -eq 2 ] || fail "--trace-every '$k' exited $rc, want 2"
        grep -q -- "--trace-every" "$work/err" || fail "--trace-every '$k': message does not name it: $(cat "$work/err")"
        [ -z "$k" ] || grep -qF -- "'$k'" "$work/err" || fail "--trace-every '$k': message does not quote it: $(cat "$work/err")"
    done
    sim "$ea" --duration 1 --out "$work/bad" --trace-every 2 --no-trace
    [ "$rc" -eq 2 ] || fail "--trace-every with --no-trace exited $rc, want 2"
    grep -q -- "--no-trace and --trace-every exclude each other" "$work/err" || fail "message: $(cat "$work/err")"
    sim "$ea" --duration 1 --trace-every 2
    [ "$rc" -eq 2 ] || fail "--trace-every without --out exited $rc, want 2"
    grep -q -- "--trace-every needs --out DIR" "$work/err" || fail "message: $(cat "$work/err")"
    ;;
duration_override)
    sim "$ea" --ideal --duration=0.5 --out "$work/run" --quiet
    [ "$rc" -eq 0 ] || fail "exited $rc: $(cat "$work/err")"
    rows=$(($(wc -l <"$work/run/trace.csv") - 1))
    [ "$rows" -eq 50 ] || fail "$rows rows, want 50"
    sim "$ea" --duration 0.3
    [ "$rc" -eq 0 ] || fail "exited $rc"
    grep -q "verdict" "$work/out" || fail "no summary on stdout"
    grep -q "0.3 s simulated" "$work/out" || fail "summary does not show 0.3 s: $(cat "$work/out")"
    # 0.004 s at 100 Hz is 0 periods: an error, not an empty run that exits 0.
    sim "$ea" --ideal --duration 0.004
    [ "$rc" -eq 2 ] || fail "--duration 0.004 exited $rc, want 2"
    grep -q -- "--duration: gives 0 control periods" "$work/err" || fail "message: $(cat "$work/err")"
    [ -s "$work/out" ] && fail "--duration 0.004 printed a summary"
    ;;
realistic_out)
    # Realistic is the default: the ideal columns (true state) and then the
    # estimate, measurement, drive and camera columns.
    sim "$ea" --duration 3 --out "$work/run" --quiet
    [ "$rc" -eq 0 ] || fail "exited $rc: $(cat "$work/err")"
    trace="$work/run/trace.csv"
    ideal_header="t,theta_r,x_r,y_r,theta_N,x_N,y_N,beta_1,beta_2,beta_3,omega_0,v_0,omega_Nr,v_Nr,e_theta,e_x,e_y,e_pos,omega_0_raw,v_0_raw,scale,wheel_right,wheel_left,jackknife,fault"
    extra="theta_N_est,x_N_est,y_N_est,beta_meas_1,beta_meas_2,beta_meas_3,wheel_meas_right,wheel_meas_left,wheel_true_right,wheel_true_left,voltage_right,voltage_left,current_right,current_left,camera,camera_theta,camera_x,camera_y,camera_capture_t,camera_outlier,camera_accepted,camera_rejected,status,stop_factor,target_fault,drive_factor"
    [ "$(head -1 "$trace")" = "$ideal_header,$extra" ] || fail "header: $(head -1 "$trace")"
    rows=$(($(wc -l <"$trace") - 1))
    [ "$rows" -eq 300 ] || fail "$rows rows, want 300"
    cols=$(awk -F, 'NR > 1 && NF != 51 { bad++ } END { print bad + 0 }' "$trace")
    [ "$cols" -eq 0 ] || fail "$cols rows without 51 columns"
    grep -qi "nan" "$trace" && fail "a NaN in the trace"
    # 77: ctest reports the case as skipped (SKIP_RETURN_CODE), not as passed.
    [ -n "$NSNT_PYTHON3" ] || { echo "SKIPPED: no python3, summary.json not parsed"; exit 77; }
    "$NSNT_PYTHON3" - "$work/run/summary.json" <<'PY' || fail "summary.json"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["mode"] == "realistic", d["mode"]
assert d["seed"] == 1, d["seed"]
assert d["camera"]["delivered"] > 60 and d["camera"]["accepted"] > 60, d["camera"]
assert 0 < d["estimation"]["position_rms_m"] < 0.01, d["estimation"]
assert d["drives"]["max_current_A"] <= d["drives"]["current_limit_A"]
assert d["stop"]["camera_silent"] is False
c = d["can"]
assert c["enabled"] is True and c["bitrate_bps"] == 1e6, c
assert 0.05 < c["bus_load"] < 0.5, c["bus_load"]
assert c["messages"]["camera_pose"]["delivered"] == d["camera"]["delivered"], c["messages"]["camera_pose"]
assert all(n == 0 for n in c["dsp"]["refused"].values()), c["dsp"]["refused"]
assert c["pc"]["decoded"] == c["pc"]["received"] > 0, c["pc"]
PY
    ;;
seed_bytes)
    # Same seed, same bytes; another seed, other bytes; --seed beats sensors.seed.
    sim "$ea" --duration 5 --out "$work/a" --quiet
    [ "$rc" -eq 0 ] || fail "run a exited $rc"
    sim "$ea" --duration 5 --out "$work/b" --quiet
    [ "$rc" -eq 0 ] || fail "run b exited $rc"
    cmp -s "$work/a/trace.csv" "$work/b/trace.csv" || fail "two runs with seed 1 differ"
    sim "$ea" --duration 5 --seed 1 --out "$work/c" --quiet
    cmp -s "$work/a/trace.csv" "$work/c/trace.csv" || fail "--seed 1 differs from sensors.seed: 1"
    sim "$ea" --duration 5 --seed 2 --out "$work/d" --quiet
    [ "$rc" -eq 0 ] || fail "run d exited $rc"
    cmp -s "$work/a/trace.csv" "$work/d/trace.csv" && fail "seeds 1 and 2 gave identical traces"
    grep -q '"seed": 2' "$work/d/summary.json" || fail "summary lacks seed 2"
    # The ideal mode has no randomness at all: --seed changes nothing there.
    sim "$ea" --ideal --duration 2 --seed 5 --out "$work/e" --quiet
    sim "$ea" --ideal --duration 2 --seed 6 --out "$work/f" --quiet
    cmp -s "$work/e/trace.csv" "$work/f/trace.csv" || fail "--seed changed an ideal run"
    ;;
realtime)
    # Paced to the wall clock: 0.5 s simulated take at least ~0.5 s (loose:
    # this asserts that pacing happens, not how precisely).
    start=$(date +%s%N)
    sim "$ea" --realtime --duration 0.5 --quiet
    [ "$rc" -eq 0 ] || fail "exited $rc"
    elapsed_ms=$((($(date +%s%N) - start) / 1000000))
    [ "$elapsed_ms" -ge 400 ] || fail "0.5 s paced run took only $elapsed_ms ms"
    ;;
fail_on)
    # --fail-on: exit 3 at that verdict or a worse one, 0 otherwise; the run's
    # outputs are written either way. EA ideal converges (docs/scenarios.md);
    # tighter thresholds (--set) make the same run bounded, then poor.
    eb="$NSNT_SOURCE_DIR/scenarios/EB.yaml"
    bounded="metrics.verdict.converged_position=0.0001"
    poor="metrics.verdict={converged_position: 0.00001, bounded_position: 0.0001}"
    expect() { # VERDICT FAIL_ON RC ARGS...
        local verdict=$1 fail_on=$2 want=$3
        shift 3
        sim "$ea" --ideal --quiet --no-trace --out "$work/$verdict-$fail_on" --fail-on "$fail_on" "$@"
        [ "$rc" -eq "$want" ] || fail "$verdict run, --fail-on $fail_on: exited $rc, want $want: $(cat "$work/err")"
        grep -q "\"verdict\": \"$verdict\"" "$work/$verdict-$fail_on/summary.json" ||
            fail "$verdict run: summary.json says $(grep '"verdict"' "$work/$verdict-$fail_on/summary.json")"
        if [ "$want" -eq 3 ]; then
            grep -q "^nsnt-sim: --fail-on $fail_on: the verdict is $verdict (" "$work/err" ||
                fail "$verdict run, --fail-on $fail_on: message '$(cat "$work/err")'"
        else
            [ ! -s "$work/err" ] || fail "$verdict run, --fail-on $fail_on: stderr '$(cat "$work/err")'"
        fi
    }
    expect converged bounded 0
    expect converged poor 0
    expect bounded bounded 3 --set "$bounded"
    expect bounded poor 0 --set "$bounded"
    expect poor poor 3 --set "$poor"
    expect poor bounded 3 --set "$poor"
    # The shipped EB is bounded in ideal mode (its model mismatch, Sec. V).
    sim "$eb" --ideal --quiet --fail-on bounded
    [ "$rc" -eq 3 ] || fail "EB ideal, --fail-on bounded: exited $rc, want 3"
    # Without --fail-on any verdict exits 0; a bad value is a bad argument.
    sim "$eb" --ideal --quiet
    [ "$rc" -eq 0 ] || fail "EB ideal without --fail-on: exited $rc, want 0"
    sim "$ea" --ideal --quiet --fail-on converged
    [ "$rc" -eq 2 ] || fail "--fail-on converged: exited $rc, want 2"
    [ "$(cat "$work/err")" = 'nsnt-sim: --fail-on: must be poor or bounded, not "converged"' ] ||
        fail "--fail-on converged: $(cat "$work/err")"
    ;;
out_unwritable)
    touch "$work/a_file"
    sim "$ea" --duration 0.1 --out "$work/a_file/sub" --quiet
    [ "$rc" -eq 1 ] || fail "exited $rc, want 1"
    grep -q "cannot create" "$work/err" || fail "message: $(cat "$work/err")"
    ;;
*)
    fail "unknown case $1"
    ;;
esac
echo "PASS: $1"

#!/usr/bin/env bash
# tests/viewer/run_viewer_test.sh: one end-to-end run of sgview, then checks of what it did.
#
#   run_viewer_test.sh [checks] -- SGVIEW [sgview arguments]
#
# Checks (each optional, any order):
#   --display              sgview opens a window: run it on a private Xvfb server (Mesa's
#                          llvmpipe draws). Without Xvfb installed the test is skipped: exit 77,
#                          ctest's SKIP_RETURN_CODE for these tests; with SG_REQUIRE_XVFB=1 in
#                          the environment (scripts/test.sh, as CI runs) it fails instead (exit 1),
#                          so that a run without Xvfb cannot pass with these tests unrun.
#   --out DIR              where the run's files go (created; default: the current folder)
#   --sg PATH              the sg tool, for the checks below that compare with it
#   --expect-exit N        sgview's exit status (default 0)
#   --expect-output RE     sgview's stdout + stderr must match the extended regex RE
#   --dump NAME            passes --dump DIR/NAME to sgview
#   --dump-has RE          the dump must match RE (grep -E); repeatable
#   --dump-lacks RE        the dump must not match RE; repeatable
#   --dump-equals "ARGS"   the dump must equal `sg dump ARGS` byte for byte
#   --screenshot NAME      passes --screenshot DIR/NAME to sgview
#   --golden PNG           compare the screenshot with PNG (sg diff, with --tolerance and
#                          --max-fraction); SG_UPDATE_GOLDENS=1 copies the screenshot to PNG
#   --same-as-render "ARGS"
#                          compare the screenshot with `sg render ARGS -o DIR/render.png`
#   --tolerance N --max-fraction F   for --golden and --same-as-render
#   --max-difference N --max-mean-excess M   likewise, passed on to sg diff when given
#   --preload LIB          runs sgview (not the X server) with LIB in LD_PRELOAD
#   --terminate-after S    for an interactive run (no --frames), which runs until closed: send
#                          it SIGTERM after S seconds, which closes its window as File > Quit does
#   --terminate-when RE    likewise, once its output matches RE (waiting up to 60 s)
set -uo pipefail

display=0 out=. sg="" expect_exit=0 expect_output="" dump="" screenshot="" golden=""
dump_equals="" same_as_render="" tolerance=0 max_fraction=0 preload=""
caps=()
terminate_after="" terminate_when=""
dump_has=() dump_lacks=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    case "$1" in
        --display) display=1 ;;
        --out) out=$2; shift ;;
        --sg) sg=$2; shift ;;
        --expect-exit) expect_exit=$2; shift ;;
        --expect-output) expect_output=$2; shift ;;
        --dump) dump=$2; shift ;;
        --dump-has) dump_has+=("$2"); shift ;;
        --dump-lacks) dump_lacks+=("$2"); shift ;;
        --dump-equals) dump_equals=$2; shift ;;
        --screenshot) screenshot=$2; shift ;;
        --golden) golden=$2; shift ;;
        --same-as-render) same_as_render=$2; shift ;;
        --tolerance) tolerance=$2; shift ;;
        --max-fraction) max_fraction=$2; shift ;;
        --max-difference | --max-mean-excess) caps+=("$1" "$2"); shift ;;
        --preload) preload=$2; shift ;;
        --terminate-after) terminate_after=$2; shift ;;
        --terminate-when) terminate_when=$2; shift ;;
        *) echo "run_viewer_test.sh: unknown check '$1'" >&2; exit 2 ;;
    esac
    shift
done
[ "${1:-}" = "--" ] || { echo "run_viewer_test.sh: missing '-- SGVIEW ...'" >&2; exit 2; }
shift
mkdir -p "$out"

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

command=("$@")
[ -n "$dump" ] && command+=(--dump "$out/$dump")
[ -n "$screenshot" ] && command+=(--screenshot "$out/$screenshot")
[ -n "$preload" ] && command=(env "LD_PRELOAD=$preload" "${command[@]}")
# Xvfb picks a free display itself and writes its number to -displayfd once it accepts clients.
# (xvfb-run instead probes for a free number, which races with the tests beside it, and its exit
# status is its own whenever removing its temporary folder fails.)
start_private_x_server() {
    local number_file="$out/xvfb.display" log="$out/xvfb.log"
    : >"$number_file"
    # 24-bit colour, larger than any test window.
    Xvfb -displayfd 3 -screen 0 1920x1200x24 -nolisten tcp 3>"$number_file" >"$log" 2>&1 &
    xvfb_pid=$!
    trap 'kill "$xvfb_pid" 2>/dev/null; wait "$xvfb_pid" 2>/dev/null' EXIT
    local tries=0
    until grep -Eq '^[0-9]+$' "$number_file"; do
        kill -0 "$xvfb_pid" 2>/dev/null || fail "Xvfb stopped before it was ready: $(tail -3 "$log")"
        tries=$((tries + 1))
        [ "$tries" -le 200 ] || fail "Xvfb gave no display number in 20 s (see $log)"
        sleep 0.1
    done
    export DISPLAY=":$(cat "$number_file")"
    echo "+ Xvfb on $DISPLAY"
}

if [ "$display" = 1 ]; then
    if ! command -v Xvfb >/dev/null; then
        [ "${SG_REQUIRE_XVFB:-0}" = 1 ] &&
            fail "Xvfb is not installed (apt-get install xvfb), and SG_REQUIRE_XVFB=1 wants it"
        echo "SKIP: Xvfb is not installed (apt-get install xvfb)"
        exit 77
    fi
    start_private_x_server
fi
rm -f ${dump:+"$out/$dump"} ${screenshot:+"$out/$screenshot"}

# An interactive run in the background, ended by SIGTERM once it has run long enough.
run_until_terminated() {
    local log="$out/output.txt" tries=0
    : >"$log"
    "${command[@]}" >"$log" 2>&1 &
    local pid=$!
    if [ -n "$terminate_when" ]; then
        until grep -Eq -- "$terminate_when" "$log"; do
            kill -0 "$pid" 2>/dev/null || break
            tries=$((tries + 1))
            [ "$tries" -le 600 ] || { kill -KILL "$pid"; fail "no output matched $terminate_when in 60 s"; }
            sleep 0.1
        done
    fi
    [ -n "$terminate_after" ] && sleep "$terminate_after"
    kill -TERM "$pid" 2>/dev/null
    wait "$pid"
    status=$?
    output=$(cat "$log")
}

echo "+ ${command[*]}"
if [ -n "$terminate_after$terminate_when" ]; then
    run_until_terminated
else
    output=$("${command[@]}" 2>&1)
    status=$?
fi
echo "$output"
[ "$status" = "$expect_exit" ] || fail "exit status $status, expected $expect_exit"
if [ -n "$expect_output" ] && ! grep -Eq -- "$expect_output" <<<"$output"; then
    fail "the output does not match: $expect_output"
fi

if [ -n "$dump" ]; then
    [ -f "$out/$dump" ] || fail "no dump at $out/$dump"
    for re in "${dump_has[@]}"; do
        grep -Eq -- "$re" "$out/$dump" || fail "the dump does not match: $re"
    done
    for re in "${dump_lacks[@]}"; do
        ! grep -Eq -- "$re" "$out/$dump" || fail "the dump matches what it must not: $re"
    done
    if [ -n "$dump_equals" ]; then
        # shellcheck disable=SC2086  # the arguments are a list on purpose
        "$sg" dump $dump_equals >"$out/$dump.sg-dump" || fail "sg dump $dump_equals failed"
        if ! cmp -s "$out/$dump.sg-dump" "$out/$dump"; then
            diff "$out/$dump.sg-dump" "$out/$dump" | head -20
            fail "sgview's dump differs from sg dump $dump_equals"
        fi
        echo "the dump equals sg dump $dump_equals"
    fi
fi

compare() {  # expected actual
    "$sg" diff "$1" "$2" --tolerance "$tolerance" --max-fraction "$max_fraction" "${caps[@]}" \
        -o "$out/${screenshot%.png}.diff.png" || fail "$2 differs from $1 (see $out)"
}

if [ -n "$screenshot" ]; then
    [ -f "$out/$screenshot" ] || fail "no screenshot at $out/$screenshot"
    if [ -n "$golden" ]; then
        if [ "${SG_UPDATE_GOLDENS:-0}" = 1 ]; then
            cp "$out/$screenshot" "$golden"
            echo "updated the golden $golden"
        else
            [ -f "$golden" ] || fail "no golden $golden (SG_UPDATE_GOLDENS=1 makes it)"
            compare "$golden" "$out/$screenshot"
        fi
    fi
    if [ -n "$same_as_render" ]; then
        # shellcheck disable=SC2086
        "$sg" render $same_as_render -o "$out/render.png" || fail "sg render failed"
        compare "$out/render.png" "$out/$screenshot"
    fi
fi
exit 0

# start_modes.sh — sourced by run_window_tests.sh (mode "start-modes"): the explorer started in lecture
# mode at a step (--lecture-step N) or in challenge mode with a challenge started (--challenge NAME),
# as the web page's ?lecture=N and ?challenge=NAME start it. Each opens its window (the layout file's
# lecture.window, challenge.window) and reports its state after a scripted run; a step out of range or
# an unknown challenge is refused before a window opens, with the range or the known names.

# Runs the explorer for a few frames with ARGS; its report goes to $work/NAME.out.
start_mode_run() {  # name args...
    local name=$1
    shift
    "$shadelab" "$@" --size 1400x800 --frames 8 --screenshot "$work/$name.png" --layout-file "$work/$name.txt" \
        >"$work/$name.out" 2>&1 || fail "shadelab $* failed: $(cat "$work/$name.out")"
}

# The explorer must refuse ARGS with exit 2 and a message matching PATTERN, and write no screenshot.
start_mode_refused() {  # pattern args...
    local pattern=$1 status=0
    shift
    rm -f "$work/refused.png"
    "$shadelab" "$@" --screenshot "$work/refused.png" >"$work/refused.out" 2>&1 || status=$?
    echo "shadelab $*: exit $status: $(cat "$work/refused.out")"
    [[ $status -eq 2 ]] || fail "shadelab $* exited $status, not 2"
    grep -qE "$pattern" "$work/refused.out" || fail "shadelab $*: the message does not match '$pattern'"
    [[ ! -e "$work/refused.png" ]] || fail "shadelab $* wrote a screenshot"
}

run_start_modes() {
    start_xvfb
    local name examples steps last names
    examples="$(realpath "$data/../../../examples")"
    # What the lists hold: the lecture's number of steps and last file, the challenges' names.
    steps=$(python3 -c 'import json, sys; print(len(json.load(open(sys.argv[1]))["steps"]))' "$examples/lecture/lecture.json")
    last=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["steps"][-1]["file"])' "$examples/lecture/lecture.json")
    names=$(python3 -c 'import json, sys; print(", ".join(c["file"][:-5] for c in json.load(open(sys.argv[1]))["challenges"]))' \
        "$examples/challenges/challenges.json")

    step "--lecture-step N opens the Lecture window at step N"
    start_mode_run step4 --lecture-step 4
    cat "$work/step4.out"
    grep -q "^lecture.window " "$work/step4.txt" || fail "--lecture-step 4 opened no Lecture window"
    grep -q "^shadelab: lecture step=4 of=$steps file=04-" "$work/step4.out" || fail "--lecture-step 4 is not at step 4"
    start_mode_run last --lecture-step "$steps"
    grep -q "^shadelab: lecture step=$steps of=$steps file=$last$" "$work/last.out" ||
        fail "--lecture-step $steps is not the last step: $(cat "$work/last.out")"

    step "--challenge NAME starts that challenge in the Challenge window, for every challenge"
    for name in ${names//,/}; do
        start_mode_run "challenge-$name" --challenge "$name"
        grep -q "^challenge.window " "$work/challenge-$name.txt" || fail "--challenge $name opened no Challenge window"
        grep -E "^shadelab: challenge $name.json score=" "$work/challenge-$name.out" ||
            fail "--challenge $name did not start it: $(cat "$work/challenge-$name.out")"
    done
    start_mode_run plain "$data/red_plastic_coarse.json"
    expect "the started challenge replaces the scene" differ "$work/plain.png" "$work/challenge-gold.png" 0.05

    step "a step out of range and an unknown challenge are refused, naming what is valid"
    local range="the lecture has $steps steps: give 1 to $steps"
    start_mode_refused "$range" --lecture-step 0
    start_mode_refused "$range" --lecture-step $((steps + 1))
    start_mode_refused "$range" --lecture-step two
    start_mode_refused "no such challenge; the challenges: $names$" --challenge nope
    completed=1
}

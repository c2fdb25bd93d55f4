#!/usr/bin/env bash
# Runs every command of README.md's "Using reel" block, in order, and fails if one exits
# non-zero or prints nothing (test cli.readme_using_reel_commands, labels cli and e2e).
# The commands are read from README.md itself, so the README and this test cannot drift.
#
#   readme_commands.sh SOURCE_DIR REEL SHARED_DIR WORK
#
# SOURCE_DIR is the clone (README.md, configs/), REEL the built `reel`, SHARED_DIR the
# folder beside the clone that holds data/ (../shared), WORK a scratch folder, emptied first.
#
# The commands run as written, from the root of a scratch clone WORK/reel laid out like a
# real one: configs/ is a copy of the clone's, build/renderer/reel links to REEL and
# WORK/shared to SHARED_DIR, so `../shared/data/...` and the jobs' relative paths resolve as
# in a clone, and every output lands under WORK. One substitution, to keep the test to well
# under a minute on two cores: the copied configs/demo.yaml renders 64x36 at 1 sample per
# pixel instead of 640x360 at 4 (same clip, same 48 frames, same keys otherwise). Lines of
# the form NAME=value (R=build/renderer/reel) are assignments, given to every later command.
#
# Before that it checks that the README's test command is the one .ci/run runs: CI runs
# "the test command that README.md gives", spelled out in .ci/run.
set -uo pipefail

source_dir=$1 reel=$2 shared_dir=$3 work=$4
readme=$source_dir/README.md

fail() {
    echo "readme_commands: $*" >&2
    exit 1
}

# The two commands for a fresh machine, and the one CI runs.
grep -qx 'bash .ci/install-deps && make demo' "$readme" ||
    fail "README.md lacks the line 'bash .ci/install-deps && make demo'"
grep -qx 'make test' "$readme" || fail "README.md lacks the line 'make test'"
grep -qx 'make test' "$source_dir/.ci/run" || fail ".ci/run does not run 'make test'"

# The first ```sh block after the heading "## Using reel".
block=$(awk '/^## Using reel$/ { section = 1; next }
             section && /^## / { exit }
             section && !inside && /^```sh$/ { inside = 1; next }
             inside && /^```$/ { exit }
             inside { print }' "$readme")
[[ -n $block ]] || fail "no \`\`\`sh block under '## Using reel' in $readme"

# The scratch clone.
rm -rf "$work"
mkdir -p "$work/reel/build/renderer" || fail "cannot make $work"
ln -s "$reel" "$work/reel/build/renderer/reel"
ln -s "$shared_dir" "$work/shared"
cp -r "$source_dir/configs" "$work/reel/configs"
demo=$work/reel/configs/demo.yaml
full_size='image: {width: 640, height: 360, spp: 4}'
grep -qF "$full_size" "$demo" ||
    fail "configs/demo.yaml has no line '$full_size' for this test to make smaller; update the test"
sed -i "s/$full_size/image: {width: 64, height: 36, spp: 1}/" "$demo"

cd "$work/reel" || fail "cannot enter $work/reel"
assignments=""
count=0
while IFS= read -r line; do
    [[ -z ${line//[[:space:]]/} ]] && continue
    if [[ $line =~ ^[A-Za-z_][A-Za-z0-9_]*=[^[:space:]]*$ ]]; then
        assignments+="$line; "
        continue
    fi
    count=$((count + 1))
    echo "\$ $line"
    log=$work/command_$count.log
    start=$SECONDS
    timeout 120 bash -c "$assignments$line" </dev/null >"$log" 2>&1
    rc=$?
    sed -n '1,6p' "$log" | sed 's/^/    /'
    lines=$(wc -l <"$log")
    ((lines > 6)) && echo "    ... ($lines lines)"
    echo "    -> exit $rc, $((SECONDS - start)) s"
    if ((rc != 0)); then
        cat "$log" >&2
        fail "command $count exited with $rc: $line"
    fi
    [[ -s $log ]] || fail "command $count printed nothing: $line"
done <<<"$block"
((count >= 10)) || fail "only $count commands under '## Using reel'; did the block's format change?"
echo "readme_commands: all $count commands of README.md's 'Using reel' block passed"

#!/usr/bin/env bash
# The README's commands cannot drift from the program: every `build/pendular SUB ...` the README
# shows (its command reference and the commands quoted in its text) names a subcommand that exists
# and only options that SUB's --help lists; every option a --help lists appears in the README's
# command reference; every repository path such a command names exists.
set -u
program=$1
source_dir=$2
fail_count=0
fail() { echo "FAIL: $*"; fail_count=$((fail_count + 1)); }
readme="$source_dir/README.md"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# The command reference: the code block lines from "build/pendular SUB" to the next such line.
awk '/^```/ {inside = !inside; next} inside' "$readme" | awk '
  /^build\/pendular / {sub_command = $2}
  sub_command != "" && /^(build\/pendular |  +)/ {print sub_command "\t" $0}
  !/^(build\/pendular |  +)/ {sub_command = ""}' > "$out/reference"
# Commands quoted in the text: `build/pendular SUB ...`, also when the quote spans two lines
tr '\n' ' ' < "$readme" | grep -o '`build/pendular [^`]*`' | tr -d '`' | tr -s ' ' | awk '{print $2 "\t" $0}' > "$out/quoted"
[ -s "$out/reference" ] || fail "no command reference found in README.md"

subcommands=$(cut -f1 "$out/reference" "$out/quoted" | sort -u)
for sub in $subcommands; do
  if ! "$program" "$sub" --help > "$out/help-$sub" 2>&1; then
    fail "README shows 'build/pendular $sub', which is not a subcommand"
    continue
  fi
  help_options=$(grep -oE -- '--[a-z][a-z0-9-]*' "$out/help-$sub" | grep -v -x -- '--help' | sort -u)
  shown=$(awk -F'\t' -v s="$sub" '$1 == s {print $2}' "$out/reference" "$out/quoted" | grep -oE -- '--[a-z][a-z0-9-]*' | sort -u)
  for option in $shown; do
    grep -q -x -- "$option" <<< "$help_options" || fail "README: 'build/pendular $sub' with $option, which its --help does not list"
  done
  referenced=$(awk -F'\t' -v s="$sub" '$1 == s {print $2}' "$out/reference" | grep -oE -- '--[a-z][a-z0-9-]*' | sort -u)
  for option in $help_options; do
    grep -q -x -- "$option" <<< "$referenced" || fail "'build/pendular $sub --help' lists $option, which README's command reference does not show"
  done
done
# Each subcommand of the program is in the reference.
for sub in $("$program" --help | awk '/^Subcommands:/ {on = 1; next} on && NF {print $1}'); do
  cut -f1 "$out/reference" | grep -q -x "$sub" || fail "subcommand $sub is missing from README's command reference"
done
# Repository paths named by the quoted commands exist.
for path in $(cut -f2 "$out/quoted" | grep -oE '(experiments|tests|materials|validation)/[A-Za-z0-9_./-]+' | sort -u); do
  [ -e "$source_dir/$path" ] || fail "README quotes a command with $path, which does not exist"
done
# Every subcommand's --help ends with an example that uses only its own options and existing paths;
# the cheap ones are run as printed (with /tmp/samples replaced by a fresh directory).
for sub in $subcommands; do
  examples=$(awk '/^Examples?( |:)/ {on = 1; next} on && /^  build\/pendular / {print}' "$out/help-$sub")
  [ -n "$examples" ] || { fail "'build/pendular $sub --help' shows no example"; continue; }
  while IFS= read -r example; do
    for option in $(grep -oE -- '--[a-z][a-z0-9-]*' <<< "$example"); do
      grep -q -- "$option" "$out/help-$sub" || fail "the example '$example' uses $option, which '$sub --help' does not list"
    done
    for path in $(grep -oE '(experiments|tests|materials|validation)/[A-Za-z0-9_./-]+' <<< "$example"); do
      [ -e "$source_dir/$path" ] || fail "the example '$example' names $path, which does not exist"
    done
    case "$sub" in
      capillary | theory | prepare | plan)
        read -r -a words <<< "${example//\/tmp\/samples/$out/samples}"
        (cd "$source_dir" && "$program" "${words[@]:1}" > /dev/null 2> "$out/example.log") \
          || fail "the example '$example' exited $?: $(tail -2 "$out/example.log")" ;;
    esac
  done <<< "$examples"
done
[ "$fail_count" -eq 0 ] || exit 1
echo "README commands: $(wc -l < "$out/quoted") quoted commands and the reference of $(echo $subcommands | wc -w) subcommands agree with --help"

#!/usr/bin/env bash
# `pendular capillary`: CSV header and values, zero beyond rupture, and one-line usage errors (exit 2).
set -u
program=$1
fail() { echo "FAIL: $*"; exit 1; }

out=$("$program" capillary --r1 1e-3 --r2 1e-3 --volume 1e-11 --gaps 0:3e-4:4) || fail "good call exited $?"
expected='gap_m,force_N,rupture_gap_m
0,-0.000399776648,0.000215443469
0.0001,-0.000124496468,0.000215443469
0.0002,-4.66436233e-05,0.000215443469
0.0003,0,0.000215443469'
# Values derived in tests/engine/test_capillary_law.cpp (R = 1 mm, V = 1e-11 m^3): f_0 = -3.997766e-4 N.
[ "$out" = "$expected" ] || fail "unexpected table:
$out"

out=$("$program" capillary --r1 1e-3 --r2 1e-3 --volume 1e-11 --gap -1e-6 5e-5) || fail "--gap list exited $?"
[ "$(echo "$out" | sed -n 3p)" = "5e-05,-0.000220066592,0.000215443469" ] || fail "--gap list: $out"

# --model young-laplace: the numerical bridge beside the law, same sign, zero past its own rupture
# (2.19e-4 m here, tests/validation/test_young_laplace.cpp checks it against Willett et al.).
out=$("$program" capillary --r1 1e-3 --r2 1e-3 --volume 1e-11 --gap 0 3e-4 --model young-laplace) || fail "--model young-laplace exited $?"
[ "$(echo "$out" | head -1)" = "gap_m,force_N,rupture_gap_m,young_laplace_force_N,young_laplace_rupture_gap_m,relative_difference,young_laplace_solution" ] ||
  fail "young-laplace header: $out"
echo "$out" | awk -F, 'NR == 2 { if (!($4 < 0 && $2 / $4 > 0.95 && $2 / $4 < 1.05 && $5 > 2.1e-4 && $5 < 2.3e-4)) exit 1 }
                       NR == 3 { if ($4 != 0 || $7 != "past rupture") exit 1 }
                       NR == 2 { if ($7 != "solved") exit 1 }' || fail "young-laplace values: $out"

# Where the solver finds no bridge short of rupture (R = 1 mm, V* = 0.01, theta = 0 at 0.943 and 0.962
# of rupture: issue 42, class 8), the force is empty and the row says "no solution", never a 0 that
# reads as rupture; the columns stay seven, so the CSV parses.
rupture=$(echo "$out" | awk -F, 'NR == 2 { print $5 }')
gaps=$(awk -v r="$rupture" 'BEGIN { printf "%.9g %.9g %.9g %.9g", 0.5 * r, 0.943 * r, 0.962 * r, 1.1 * r }')
# shellcheck disable=SC2086
holes=$("$program" capillary --r1 1e-3 --r2 1e-3 --volume 1e-11 --gap $gaps --model young-laplace) ||
  fail "--model young-laplace near rupture exited $?"
echo "$holes" | awk -F, 'NF != 7 { exit 1 }
                         NR == 2 { if (!($4 < 0) || $7 != "solved") exit 1 }
                         NR == 3 || NR == 4 { if ($4 != "" || $6 != "" || $7 != "no solution" || $2 == "") exit 1 }
                         NR == 5 { if ($4 != 0 || $7 != "past rupture") exit 1 }
                         END { if (NR != 5) exit 1 }' || fail "young-laplace holes near rupture: $holes"

check_usage_error() {  # expected-word, then the arguments
  local word=$1; shift
  local err code
  err=$("$program" capillary "$@" 2>&1 >/dev/null); code=$?
  [ "$code" -eq 2 ] || fail "'$*' exited $code, expected 2"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "'$*' printed more than one line: $err"
  case "$err" in *"$word"*) ;; *) fail "'$*' error does not name $word: $err" ;; esac
}
check_usage_error --r1 --r1 -1e-3 --r2 1e-3 --volume 1e-11 --gap 0
check_usage_error --volume --r1 1e-3 --r2 1e-3 --volume 0 --gap 0
check_usage_error --gaps --r1 1e-3 --r2 1e-3 --volume 1e-11 --gaps 0:1e-4:0
check_usage_error --gaps --r1 1e-3 --r2 1e-3 --volume 1e-11 --gaps 0:x:3
check_usage_error --gap --r1 1e-3 --r2 1e-3 --volume 1e-11
check_usage_error --model --r1 1e-3 --r2 1e-3 --volume 1e-11 --gap 0 --model soap-film
# Hostile sizes and values (issue 23, item 9 and 11): a count of 1e10 aborted on std::bad_alloc, a nan gap printed nan.
check_usage_error "at most 100000" --r1 1e-3 --r2 1e-3 --volume 1e-11 --gaps 0:1e-3:10000000000
check_usage_error "finite" --r1 1e-3 --r2 1e-3 --volume 1e-11 --gap nan
check_usage_error "finite" --r1 1e-3 --r2 1e-3 --volume 1e-11 --gap 1e-5 inf
# Units as the cards write them (issue 39 item 6): the same table as the bare SI numbers.
with_units=$("$program" capillary --r1 "1 mm" --r2 2mm --volume "10 mm^3" --theta 30deg --gamma "72.8 mN/m" \
  --gap "0.05 mm" -0.01mm) || fail "capillary with units exited $?"
bare=$("$program" capillary --r1 1e-3 --r2 2e-3 --volume 1e-8 --theta 0.52359877559829882 --gamma 0.0728 \
  --gap 5e-5 -1e-5) || fail "capillary with bare SI numbers exited $?"
[ "$with_units" = "$bare" ] || fail "units and SI numbers differ: $with_units against $bare"
check_usage_error "between 0 and 90 deg" --r1 1e-3 --r2 1e-3 --volume 1e-11 --theta 100deg --gap 0
check_usage_error "unknown unit" --r1 "0.5 furlong" --r2 1e-3 --volume 1e-11 --gap 0
echo "capillary CLI: all checks passed"

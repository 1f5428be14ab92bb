#!/usr/bin/env bash
# Compare the verdicts of two validation runs (their merged results.tsv):
# every claim (driver + claim text) whose verdict differs between A and B is
# named, with both values, margins and verdicts; claims present in one run
# only are listed apart. Exits 1 if any verdict differs, 0 otherwise.
#   usage: compare_verdicts.sh A/results.tsv B/results.tsv [label_A label_B]
set -euo pipefail
a=${1:?results.tsv of run A}; b=${2:?results.tsv of run B}
la=${3:-A}; lb=${4:-B}
awk -F'\t' -v la="$la" -v lb="$lb" '
  FNR == 1 { next }                       # header
  NR == FNR { key = $1 "\t" $2; va[key] = $11; xa[key] = $4; ma[key] = $14; order[++n] = key; next }
  { key = $1 "\t" $2; vb[key] = $11; xb[key] = $4; mb[key] = $14; if (!(key in va)) onlyb[++m] = key }
  END {
    differ = 0; same = 0
    for (i = 1; i <= n; ++i) {
      k = order[i]
      if (!(k in vb)) { printf "only in %s: %s\n", la, k; continue }
      if (va[k] == vb[k]) { ++same; continue }
      ++differ
      split(k, p, "\t")
      printf "DIFFERS %s: %s: %s %s (value %s, margin %s) vs %s %s (value %s, margin %s)\n", p[1], p[2], la, va[k], xa[k],
             (ma[k] == "" ? "-" : ma[k]), lb, vb[k], xb[k], (mb[k] == "" ? "-" : mb[k])
    }
    for (j = 1; j <= m; ++j) printf "only in %s: %s\n", lb, onlyb[j]
    printf "verdicts: %d claims agree, %d differ between %s and %s\n", same, differ, la, lb
    exit differ > 0 ? 1 : 0
  }' "$a" "$b"

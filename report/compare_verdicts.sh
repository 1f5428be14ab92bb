#!/usr/bin/env bash
# Compare the verdicts of two validation runs (their merged results.tsv):
# every claim (driver + claim text) whose verdict differs between A and B is
# named, with both values, margins and verdicts, in three kinds:
#   CONTRADICTS  one run decides PASS, the other FAIL or DIFFERS: a verdict
#                that depends on the compiler or the seed (its statistics
#                are wrong: fix them, not the tolerance);
#   UNRESOLVED   one run is UNRESOLVED (within one error bar of its bound),
#                the other decided: expected now and then for a claim near
#                its bound, a sign that it needs more statistics;
#   CHANGED      any other change (INFO against a verdict, FAIL against DIFFERS).
# Claims present in one run only are listed apart. Exits 1 if any claim
# contradicts, 0 otherwise (UNRESOLVED and CHANGED are named, not fatal).
#   usage: compare_verdicts.sh A/results.tsv B/results.tsv [label_A label_B]
#   ONLY="driver ..." compares the claims of these drivers only (make
#   validate-stability ONLY=...: the report folders may hold other drivers
#   from an earlier run).
set -euo pipefail
a=${1:?results.tsv of run A}; b=${2:?results.tsv of run B}
la=${3:-A}; lb=${4:-B}
awk -F'\t' -v la="$la" -v lb="$lb" -v only="${ONLY:-}" '
  BEGIN { nk = split(only, ks, " "); for (i = 1; i <= nk; ++i) keep[ks[i]] = 1 }
  FNR == 1 { next }                       # header
  nk > 0 && !($1 in keep) { next }
  NR == FNR { key = $1 "\t" $2; va[key] = $11; xa[key] = $4; ma[key] = $14; order[++n] = key; next }
  { key = $1 "\t" $2; vb[key] = $11; xb[key] = $4; mb[key] = $14; if (!(key in va)) onlyb[++m] = key }
  function side(v) { return v == "PASS" ? "in" : (v == "FAIL" || v == "DIFFERS") ? "out" : v }
  END {
    contra = 0; unres = 0; changed = 0; same = 0
    for (i = 1; i <= n; ++i) {
      k = order[i]
      if (!(k in vb)) { printf "only in %s: %s\n", la, k; continue }
      if (va[k] == vb[k]) { ++same; continue }
      sa = side(va[k]); sb = side(vb[k])
      if ((sa == "in" && sb == "out") || (sa == "out" && sb == "in")) { kind = "CONTRADICTS"; ++contra }
      else if (va[k] == "UNRESOLVED" || vb[k] == "UNRESOLVED") { kind = "UNRESOLVED"; ++unres }
      else { kind = "CHANGED"; ++changed }
      split(k, p, "\t")
      printf "%s %s: %s: %s %s (value %s, margin %s) vs %s %s (value %s, margin %s)\n", kind, p[1], p[2], la, va[k], xa[k],
             (ma[k] == "" ? "-" : ma[k]), lb, vb[k], xb[k], (mb[k] == "" ? "-" : mb[k])
    }
    for (j = 1; j <= m; ++j) printf "only in %s: %s\n", lb, onlyb[j]
    printf "verdicts: %d claims agree, %d contradict, %d change to or from UNRESOLVED, %d change otherwise between %s and %s\n",
           same, contra, unres, changed, la, lb
    exit contra > 0 ? 1 : 0
  }' "$a" "$b"

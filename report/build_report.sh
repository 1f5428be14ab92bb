#!/usr/bin/env bash
# Assemble the validation report from the drivers' folders:
#   R/<driver>/results.tsv, figures.tsv, *.png, *.svg, log.txt, exit_code, wall_s,
#   cpu_s (the driver's getrusage CPU time), span (its start and end, epoch s)
# into R/index.html and R/results.tsv. Exits 1 if any claim failed or any
# driver crashed, after writing the report. An UNRESOLVED claim (within one
# error bar of its bound: validation/drivers/driver.hpp, Row) is listed apart
# and does not fail the report: its statistics cannot decide it, and a rerun
# with another seed or compiler could land on either side.
set -euo pipefail
R=${1:?report folder}
TIER=${2:-quick}
FIGS="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/paper_figures.tsv"
cd "$R"
esc() { sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g'; }

drivers=()
for d in */; do d=${d%/}; [ -f "$d/exit_code" ] && drivers+=("$d"); done

# merged results table (header once)
{
  printf 'driver\tclaim\tmetric\tvalue\terror_bar\treference\treference_source\tpaper_value\trel_error\ttolerance\tverdict\trun_time_s\tnote\tmargin_se\texplanation\n'
  for d in "${drivers[@]}"; do if [ -f "$d/results.tsv" ]; then tail -n +2 "$d/results.tsv"; fi; done
} > results.tsv.tmp && mv results.tsv.tmp results.tsv

npass=$(awk -F'\t' 'NR>1 && $11=="PASS"' results.tsv | wc -l)
nfail=$(awk -F'\t' 'NR>1 && $11=="FAIL"' results.tsv | wc -l)
ninfo=$(awk -F'\t' 'NR>1 && $11=="INFO"' results.tsv | wc -l)
ndiff=$(awk -F'\t' 'NR>1 && $11=="DIFFERS"' results.tsv | wc -l)
nunres=$(awk -F'\t' 'NR>1 && $11=="UNRESOLVED"' results.tsv | wc -l)
crashed=()
for d in "${drivers[@]}"; do rc=$(cat "$d/exit_code"); if [ "$rc" -gt 1 ]; then crashed+=("$d"); fi; done

{
cat <<HTML
<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<title>sedrans validation report</title>
<style>
body{font-family:DejaVu Sans,Arial,sans-serif;max-width:1250px;margin:1em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;font-size:13px;margin:1em 0}
th,td{border:1px solid #bbb;padding:3px 6px;vertical-align:top}
th{background:#eee;position:sticky;top:0}
td.num{text-align:right;font-family:DejaVu Sans Mono,monospace}
tr.PASS td.v{background:#d8f5d8} tr.FAIL td.v{background:#f8d0d0} tr.INFO td.v{background:#e8e8f8} tr.DIFFERS td.v{background:#f8ecc8} tr.UNRESOLVED td.v{background:#f4f4a8}
figure{display:inline-block;margin:0.5em;max-width:900px;vertical-align:top}
figure img{max-width:100%;border:1px solid #ccc}
figcaption{font-size:13px}
pre{background:#f6f6f6;padding:0.5em;overflow-x:auto;font-size:12px}
</style></head><body>
<h1>sedrans validation report</h1>
<p>Tier <b>${TIER}</b>, built $(date -u '+%Y-%m-%d %H:%M UTC') on $(uname -n) ($(nproc) cores),
commit $(git -C "$OLDPWD" rev-parse --short HEAD 2>/dev/null || echo unknown).
Specification: Dur&aacute;n, Andreotti &amp; Claudin (2012), Phys. Fluids 24, 103306.
Claims: <b>${npass} pass</b>, <b>${nfail} fail</b>, ${nunres} <a href='#unresolved'>unresolved</a>
(within one error bar of their bound: they need more statistics; not a pass, not counted as failures),
${ndiff} differ from the paper with an explanation
(<a href='#explained'>DIFFERS</a>, not counted as failures), ${ninfo} informative (no tolerance).
The margin of a verdict is the distance of the value from its tolerance boundary in error bars
(positive inside). A claim is decided only at least one error bar from its boundary (PASS inside, FAIL
outside); nearer, it is UNRESOLVED. A claim without an error bar ("exact" in the margin column) is a
deterministic value (an ODE, a closed form, a count, a numerical residual), decided by its tolerance.
Merged data: <a href="results.tsv">results.tsv</a>.</p>
HTML
if [ ${#crashed[@]} -gt 0 ]; then
  echo "<p style='color:#a00'><b>Drivers that crashed:</b> ${crashed[*]} (see their logs below).</p>"
fi
# Figures of the paper: each paper figure (report/paper_figures.tsv), the
# report figures that regenerate it, and the verdicts of the claims on it.
echo "<h2 id='paper_figures'>Figures of the paper</h2>"
echo "<table><tr><th>paper</th><th>what it shows</th><th>report figures</th><th>claims: pass / fail / unresolved / informative</th><th>verdict</th></tr>"
nmissing=0
while IFS=$'\t' read -r label what stems re; do
  [ -n "$label" ] && [ "${label:0:1}" != "#" ] || continue
  links=""
  for st in $stems; do
    png=$(ls -- */"$st.png" 2>/dev/null | head -1 || true)
    if [ -n "$png" ]; then links+="<a href='$png'>$st</a> "; else links+="<span style='color:#a00'>$st (missing)</span> "; nmissing=$((nmissing + 1)); fi
  done
  read -r np nf nu ni < <(awk -F'\t' -v L="$label" -v re="$re" '
    function names(s,   i, c) { while ((i = index(s, L)) > 0) { c = substr(s, i + length(L), 1); if (c !~ /[A-Za-z0-9_]/) return 1; s = substr(s, i + length(L)) } return 0 }
    NR > 1 && (names($2) || (re != "" && ($1 "\t" $2) ~ re)) { n[$11]++ }
    END { printf "%d %d %d %d\n", n["PASS"], n["FAIL"], n["UNRESOLVED"], n["INFO"] + n["DIFFERS"] }' results.tsv)
  if [ "$nf" -gt 0 ]; then v=FAIL; vt="fails ($nf)"; elif [ "$nu" -gt 0 ]; then v=UNRESOLVED; vt="unresolved ($nu)"
  elif [ "$np" -gt 0 ]; then v=PASS; vt=pass; elif [ "$ni" -gt 0 ]; then v=INFO; vt=informative; else v=INFO; vt="figure only"; fi
  echo "<tr class='$v'><td>$label</td><td>$(printf '%s' "$what" | esc)</td><td>$links</td><td class=num>$np / $nf / $nu / $ni</td><td class=v>$vt</td></tr>"
done < "$FIGS"
echo "</table>"
[ "$nmissing" -eq 0 ] || echo "<p style='color:#a00'><b>$nmissing report figures of the paper are missing</b> (a driver crashed or was not run).</p>"
# The tier's cost: wall time from the first driver's start to the last one's
# end (make -j runs them side by side), and each driver's wall and CPU time.
echo "<h2 id='cost'>Wall and CPU time</h2>"
tier_wall=$(cat */span 2>/dev/null | awk 'NR == 1 { a = $1; b = $2 } { if ($1 < a) a = $1; if ($2 > b) b = $2 } END { if (NR) printf "%.0f", b - a }')
cpu_total=$(cat */cpu_s 2>/dev/null | awk '{ s += $1 } END { if (NR) printf "%.0f", s }')
echo "<p>Tier wall time ${tier_wall:-?} s (first driver's start to last driver's end, drivers run in parallel), CPU time of the drivers ${cpu_total:-?} s.</p>"
echo "<table><tr><th>driver</th><th>wall [s]</th><th>CPU [s]</th></tr>"
for d in "${drivers[@]}"; do
  echo "<tr><td><a href='#$d'>$d</a></td><td class=num>$(cat "$d/wall_s" 2>/dev/null || echo ?)</td><td class=num>$(cat "$d/cpu_s" 2>/dev/null || echo ?)</td></tr>"
done
echo "</table>"
echo "<h2 id='summary'>Summary</h2>"
echo "<table><tr><th>driver</th><th>claim</th><th>metric</th><th>paper value</th><th>model / reference</th><th>source</th><th>simulated</th><th>&plusmn;</th><th>rel. error</th><th>tolerance</th><th>verdict</th><th>margin [error bars]</th><th>run time [s]</th><th>note</th></tr>"
tail -n +2 results.tsv | esc | awk -F'\t' '
  function f(x) { if (x == "") return ""; if (x + 0 == 0) return (x == "0" ? "0" : x); return sprintf("%.4g", x) }
  function e(x) { if (x == "" || x + 0 == 0) return ""; return sprintf("%.2g", x) }
  function m(x, v) { if (x == "") return (v == "INFO" ? "" : "exact"); return sprintf("%+.2f", x) }
  {
  note = $13; if ($15 != "") note = (note == "" ? "" : note "; ") "<b>explained:</b> " $15
  printf "<tr class=\"%s\"><td><a href=\"#%s\">%s</a></td><td>%s</td><td>%s</td><td class=num>%s</td><td class=num>%s</td><td>%s</td><td class=num>%s</td><td class=num>%s</td><td class=num>%s</td><td class=num>%s</td><td class=v>%s</td><td class=num>%s</td><td class=num>%s</td><td>%s</td></tr>\n",
    $11, $1, $1, $2, $3, f($8), f($6), $7, f($4), e($5), e($9), f($10), $11, m($14, $11), e($12), note }'
echo "</table>"
# The claims their statistics cannot decide yet, with their margins.
echo "<h2 id='unresolved'>Unresolved claims (within one error bar of their bound)</h2>"
if [ "$nunres" -gt 0 ]; then
  echo "<p>Each value lies less than one error bar from its tolerance boundary: a rerun with another bed seed or"
  echo "compiler could put it on either side. These claims need more statistics (a longer average, an ensemble"
  echo "of seeds: the full tier); they are neither passed nor failed.</p>"
  echo "<table><tr><th>driver</th><th>claim</th><th>simulated</th><th>&plusmn;</th><th>reference</th><th>tolerance</th><th>margin [error bars]</th><th>note</th></tr>"
  tail -n +2 results.tsv | esc | awk -F'\t' '$11 == "UNRESOLVED" { printf "<tr class=\"UNRESOLVED\"><td><a href=\"#%s\">%s</a></td><td>%s</td><td class=num>%.4g</td><td class=num>%.2g</td><td class=num>%s</td><td class=num>%.4g</td><td class=v>%+.2f</td><td>%s</td></tr>\n", $1, $1, $2, $4, $5, $6, $10, $14, $13 }'
  echo "</table>"
else
  echo "<p>None in this tier.</p>"
fi
# The disagreements with the paper that the report explains, one line each.
echo "<h2 id='explained'>Explained disagreements (DIFFERS)</h2>"
if [ "$ndiff" -gt 0 ]; then
  echo "<table><tr><th>driver</th><th>claim</th><th>simulated</th><th>paper / reference</th><th>explanation and evidence</th></tr>"
  tail -n +2 results.tsv | esc | awk -F'\t' '$11 == "DIFFERS" { printf "<tr class=\"DIFFERS\"><td><a href=\"#%s\">%s</a></td><td>%s</td><td class=num>%s</td><td class=num>%s</td><td>%s</td></tr>\n", $1, $1, $2, $4, $6, $15 }'
  echo "</table>"
else
  echo "<p>None in this tier.</p>"
fi
for d in "${drivers[@]}"; do
  wall=$(cat "$d/wall_s" 2>/dev/null || echo "?")
  cpu=$(cat "$d/cpu_s" 2>/dev/null || echo "?")
  rc=$(cat "$d/exit_code")
  verdict=$([ "$rc" = 0 ] && echo "all claims pass" || ([ "$rc" = 1 ] && echo "some claims fail" || echo "crashed (exit $rc)"))
  echo "<h2 id='$d'>$d</h2><p>Wall time ${wall} s, CPU time ${cpu} s; ${verdict}. Data and gnuplot scripts: <a href='$d/'>$d/</a>, log: <a href='$d/log.txt'>log.txt</a>.</p>"
  if [ -f "$d/tables.tsv" ]; then
    while IFS=$'\t' read -r stem cap; do
      [ -n "$stem" ] && [ -f "$d/$stem.tsv" ] || continue
      echo "<p><b>$stem</b>: $(printf '%s' "$cap" | esc) (<a href='$d/$stem.tsv'>$stem.tsv</a>)</p><table>"
      esc < "$d/$stem.tsv" | awk -F'\t' '{ tag = (NR == 1 ? "th" : "td"); printf "<tr>"; for (i = 1; i <= NF; ++i) printf "<%s>%s</%s>", tag, $i, tag; print "</tr>" }'
      echo "</table>"
    done < "$d/tables.tsv"
  fi
  if [ -f "$d/figures.tsv" ]; then
    while IFS=$'\t' read -r stem cap; do
      [ -n "$stem" ] || continue
      if [ -f "$d/$stem.png" ]; then
        capesc=$(printf '%s' "$cap" | esc)
        echo "<figure><a href='$d/$stem.svg'><img src='$d/$stem.png' alt='$stem'></a><figcaption><b>$stem</b>: $capesc (<a href='$d/$stem.gp'>gnuplot script</a>)</figcaption></figure>"
      else
        echo "<p style='color:#a00'>figure $stem was not rendered (see $d/gnuplot.log)</p>"
      fi
    done < "$d/figures.tsv"
  fi
  echo "<details><summary>driver output</summary><pre>$(tail -n 60 "$d/log.txt" | esc)</pre></details>"
done
echo "</body></html>"
} > index.html.tmp && mv index.html.tmp index.html

echo "report: $(pwd)/index.html  ($npass pass, $nfail fail, $nunres unresolved, $ndiff differ (explained), $ninfo informative, ${#crashed[@]} crashed; tier wall ${tier_wall:-?} s, drivers' CPU ${cpu_total:-?} s)"
[ "$nfail" -eq 0 ] && [ ${#crashed[@]} -eq 0 ]

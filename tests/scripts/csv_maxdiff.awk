# csv_maxdiff.awk A B: the largest difference between two CSV files of the
# same shape, column by column, relative to that column's largest modulus in
# A; prints "column rel_diff" per column and fails (exit 1) if the shapes
# differ.  Used by the reproducibility test (tests/scripts/repro_lapack.sh).
BEGIN { FS = "," }
FNR == 1 { if (NR == 1) { nc = NF; for (j = 1; j <= NF; j++) name[j] = $j } else if (NF != nc) bad = 1; next }
NR == FNR { na++; for (j = 1; j <= NF; j++) { a[na, j] = $j; m = $j < 0 ? -$j : $j; if (m > amax[j]) amax[j] = m }; next }
{ nb++; if (NF != nc) bad = 1; for (j = 1; j <= NF; j++) { d = $j - a[nb, j]; d = d < 0 ? -d : d; if (d > dmax[j]) dmax[j] = d } }
END {
  if (bad || na != nb || na == 0) { print "shape mismatch: " na " and " nb " rows"; exit 1 }
  for (j = 1; j <= nc; j++) printf "%s %.3e\n", name[j], (amax[j] > 0 ? dmax[j] / amax[j] : dmax[j])
}

# Reach share against the shortest path on the 1,000 test mazes (MOOP champions, R0 and R3); the CSVs are the
# `evonav test` folders' figures/reach-vs-path-KIND.csv (8 bins of equal count, 95% Wilson bands).
set terminal pngcairo size 1000,560 font 'sans,11' noenhanced
set output 'reach-vs-path.png'
set datafile separator ','
set title 'Reach share against the shortest path to the target, 1,000 test mazes, MOOP champions (95% Wilson bands)'
set xlabel 'the shortest path to the target (cm), median of each bin'
set ylabel 'share of trials that reach the target'
set grid lc rgb '#dddddd'
set key outside right top
set yrange [0:0.06]
set style fill transparent solid 0.18 noborder
plot 'path-R0-ffnc-moop.csv' skip 1 using 1:3:4 with filledcurves lc rgb '#1f77b4' notitle, \
     'path-R0-ffnc-moop.csv' skip 1 using 1:2 with linespoints pt 7 lw 2 lc rgb '#1f77b4' title 'R0 FFNC', \
     'path-R3-ffnc-moop.csv' skip 1 using 1:3:4 with filledcurves lc rgb '#2ca02c' notitle, \
     'path-R3-ffnc-moop.csv' skip 1 using 1:2 with linespoints pt 5 lw 2 lc rgb '#2ca02c' title 'R3 FFNC', \
     'path-R0-cpnc-moop.csv' skip 1 using 1:2 with linespoints pt 6 lw 2 lc rgb '#d62728' title 'R0 CPNC', \
     'path-R3-cpnc-moop.csv' skip 1 using 1:2 with linespoints pt 4 lw 2 lc rgb '#ff7f0e' title 'R3 CPNC'

set terminal pngcairo size 1000,560 font 'sans,11' noenhanced
set output 'fig19-adapt-soop-f2-reach.png'
set datafile separator ','
set title 'Figure 19: adaptation (soop-f2), fraction of the population reaching the target (median)'
set xlabel 'generation'
set ylabel 'fraction reaching the target'
set grid lc rgb '#dddddd'
set key outside right top
set border lw 1.2
set yrange [0:1.05]
plot '../series/adapt_soop-f2_reach.csv' skip 1 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'pre-trained', \
     '../series/adapt_soop-f2_reach.csv' skip 1 using 1:3 with lines lw 2 lc rgb '#2ca02c' title 'random'

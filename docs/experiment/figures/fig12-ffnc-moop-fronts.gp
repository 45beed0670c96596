set terminal pngcairo size 1000,560 font 'sans,11' noenhanced
set output 'fig12-ffnc-moop-fronts.png'
set datafile separator ','
set title 'Figure 12: ffnc MOOP, final fronts of every run and the combined front'
set xlabel 'F1'
set ylabel 'F2'
set grid lc rgb '#dddddd'
set key outside right top
set border lw 1.2
plot '../series/fronts_ffnc-moop.csv' skip 1 using 2:3:1 with points pt 7 ps 0.7 lc variable title 'run fronts (colour = run)', \
     '../series/combined_front_ffnc-moop.csv' skip 1 using 1:2 with linespoints pt 6 ps 1.2 lw 2 lc rgb '#000000' title 'combined front'

set terminal pngcairo size 1000,560 font 'sans,11' noenhanced
set output 'fig13-moop-s-measure.png'
set datafile separator ','
set title 'Figure 13: MOOP, S-measure over runs'
set xlabel 'generation'
set ylabel 'S-measure'
set grid lc rgb '#dddddd'
set key outside right top
set border lw 1.2
set boxwidth 2.6 absolute
set style fill solid 0.35 border
set offsets 4, 4, 0, 0
plot '../series/box_cpnc-moop_s_measure.csv' skip 1 using ($1+-1.5):4:3:7:6 with candlesticks whiskerbars lc rgb '#1f77b4' lw 1.2 title 'cpnc', \
     '../series/box_cpnc-moop_s_measure.csv' skip 1 using ($1+-1.5):5:5:5:5 with candlesticks lc rgb 'black' lw 2 notitle, \
     '../series/box_cpnc-moop_s_measure.csv' skip 1 using ($1+-1.5):8 with points pt 3 ps 0.8 lc rgb 'black' notitle, \
     '../series/box_cpnc-moop_s_measure_outliers.csv' skip 1 using ($1+-1.5):2 with points pt 7 ps 0.4 lc rgb '#1f77b4' notitle, \
     '../series/box_ffnc-moop_s_measure.csv' skip 1 using ($1+1.5):4:3:7:6 with candlesticks whiskerbars lc rgb '#d62728' lw 1.2 title 'ffnc', \
     '../series/box_ffnc-moop_s_measure.csv' skip 1 using ($1+1.5):5:5:5:5 with candlesticks lc rgb 'black' lw 2 notitle, \
     '../series/box_ffnc-moop_s_measure.csv' skip 1 using ($1+1.5):8 with points pt 3 ps 0.8 lc rgb 'black' notitle, \
     '../series/box_ffnc-moop_s_measure_outliers.csv' skip 1 using ($1+1.5):2 with points pt 7 ps 0.4 lc rgb '#d62728' notitle

set terminal pngcairo size 1000,560 font 'sans,11' noenhanced
set output 'fig17-18-adapt-moop-best-f1.png'
set datafile separator ','
set title 'Figures 17/18: adaptation in the testing maze (moop), best F1 over runs'
set xlabel 'generation'
set ylabel 'best F1'
set grid lc rgb '#dddddd'
set key outside right top
set border lw 1.2
set boxwidth 2.6 absolute
set style fill solid 0.35 border
set offsets 4, 4, 0, 0
plot '../series/adapt_moop-pretrained_best_f1.csv' skip 1 using ($1+-1.5):4:3:7:6 with candlesticks whiskerbars lc rgb '#1f77b4' lw 1.2 title 'pretrained', \
     '../series/adapt_moop-pretrained_best_f1.csv' skip 1 using ($1+-1.5):5:5:5:5 with candlesticks lc rgb 'black' lw 2 notitle, \
     '../series/adapt_moop-pretrained_best_f1.csv' skip 1 using ($1+-1.5):8 with points pt 3 ps 0.8 lc rgb 'black' notitle, \
     '../series/adapt_moop-pretrained_best_f1_outliers.csv' skip 1 using ($1+-1.5):2 with points pt 7 ps 0.4 lc rgb '#1f77b4' notitle, \
     '../series/adapt_moop-random_best_f1.csv' skip 1 using ($1+1.5):4:3:7:6 with candlesticks whiskerbars lc rgb '#2ca02c' lw 1.2 title 'random', \
     '../series/adapt_moop-random_best_f1.csv' skip 1 using ($1+1.5):5:5:5:5 with candlesticks lc rgb 'black' lw 2 notitle, \
     '../series/adapt_moop-random_best_f1.csv' skip 1 using ($1+1.5):8 with points pt 3 ps 0.8 lc rgb 'black' notitle, \
     '../series/adapt_moop-random_best_f1_outliers.csv' skip 1 using ($1+1.5):2 with points pt 7 ps 0.4 lc rgb '#2ca02c' notitle

if (!exists("fmt")) fmt = 'png'
if (!exists("tmp")) tmp = '.tmp'
if (fmt eq 'png') { set terminal pngcairo size 1400,700 font ',11' } else { set terminal svg size 1400,700 font 'sans,11' }
set output 'vine_hybrid-discrete-nlopt-auglag_rank.'.fmt.tmp
set grid
set key below horizontal noenhanced
set style data yerrorlines
set autoscale fix
set offsets graph 0.03, graph 0.03, graph 0.06, graph 0.06
set offsets 0, 0, 0, 0
unset grid
set multiplot layout 1,2 title 'vine: hybrid-discrete-nlopt-auglag, rank of the goal the best path ends at (1 = closest to the start)' noenhanced
set xlabel 'planning budget (s)'
set ylabel 'goal rank'
set cbrange [0:100]
set cblabel 'share of the runs (%)'
set palette defined (0 '#ffffff', 1 '#deebf7', 30 '#6baed6', 100 '#08306b')
set xtics ('0.1' 0, '0.2' 1, '0.5' 2, '1' 3, '2' 4)
set ytics ('no path' 0, '1' 1, '2' 2, '3-4' 3, '5-8' 4, '9-16' 5, '17-32' 6, '33-64' 7, '65-128' 8)
set title 'closest, N = all, 303 runs' noenhanced
plot 'vine_hybrid-discrete-nlopt-auglag_rank.dat' index 0 using 1:2:(0.5):(0.5):3 with boxxyerror fs solid 1.0 noborder lc palette z notitle, 'vine_hybrid-discrete-nlopt-auglag_rank.dat' index 0 using 1:2:($3 >= 0.5 && $3 < 50 ? sprintf('%.0f', $3) : '') with labels notitle, 'vine_hybrid-discrete-nlopt-auglag_rank.dat' index 0 using 1:2:($3 >= 50 ? sprintf('%.0f', $3) : '') with labels tc rgb 'white' notitle
set title 'random, N = all, 303 runs' noenhanced
plot 'vine_hybrid-discrete-nlopt-auglag_rank.dat' index 1 using 1:2:(0.5):(0.5):3 with boxxyerror fs solid 1.0 noborder lc palette z notitle, 'vine_hybrid-discrete-nlopt-auglag_rank.dat' index 1 using 1:2:($3 >= 0.5 && $3 < 50 ? sprintf('%.0f', $3) : '') with labels notitle, 'vine_hybrid-discrete-nlopt-auglag_rank.dat' index 1 using 1:2:($3 >= 50 ? sprintf('%.0f', $3) : '') with labels tc rgb 'white' notitle
unset multiplot

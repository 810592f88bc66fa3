if (!exists("fmt")) fmt = 'png'
if (!exists("tmp")) tmp = '.tmp'
if (fmt eq 'png') { set terminal pngcairo size 1800,650 font ',11' } else { set terminal svg size 1800,650 font 'sans,11' }
set output 'vine_families.'.fmt.tmp
set grid
set key below horizontal noenhanced
set style data yerrorlines
set autoscale fix
set offsets graph 0.03, graph 0.03, graph 0.06, graph 0.06
set key maxcols 2
set multiplot layout 1,3 title 'vine: every planner, 2 s budget, means with 95% intervals' noenhanced
set logscale x 2
set xlabel 'goal configurations N'
set ylabel 'path length (rad)'
plot 'vine_families.dat' index 0 using ($1*2**(-0.0625)):2:3 with yerrorlines lw 2 title 'RRTConnect*+S, closest', 'vine_families.dat' index 1 using ($1*2**(-0.037500000000000006)):2:3 with yerrorlines lw 2 title 'RRTConnect*+S, random', 'vine_families.dat' index 2 using ($1*2**(-0.0125)):2:3 with yerrorlines lw 2 title 'hybrid-discrete-nlopt-auglag, closest', 'vine_families.dat' index 3 using ($1*2**(0.0125)):2:3 with yerrorlines lw 2 title 'hybrid-discrete-nlopt-auglag, random', 'vine_families.dat' index 4 using ($1*2**(0.037500000000000006)):2:3 with yerrorlines lw 2 title 'optimiser-discrete, closest', 'vine_families.dat' index 5 using ($1*2**(0.0625)):2:3 with yerrorlines lw 2 title 'optimiser-discrete, random'
set ylabel 'execution time (s)'
plot 'vine_families.dat' index 0 using ($1*2**(-0.0625)):4:5 with yerrorlines lw 2 title 'RRTConnect*+S, closest', 'vine_families.dat' index 1 using ($1*2**(-0.037500000000000006)):4:5 with yerrorlines lw 2 title 'RRTConnect*+S, random', 'vine_families.dat' index 2 using ($1*2**(-0.0125)):4:5 with yerrorlines lw 2 title 'hybrid-discrete-nlopt-auglag, closest', 'vine_families.dat' index 3 using ($1*2**(0.0125)):4:5 with yerrorlines lw 2 title 'hybrid-discrete-nlopt-auglag, random', 'vine_families.dat' index 4 using ($1*2**(0.037500000000000006)):4:5 with yerrorlines lw 2 title 'optimiser-discrete, closest', 'vine_families.dat' index 5 using ($1*2**(0.0625)):4:5 with yerrorlines lw 2 title 'optimiser-discrete, random'
set ylabel 'runs solved (%, Wilson interval)'
plot 'vine_families.dat' index 0 using ($1*2**(-0.0625)):6:7:8 with yerrorlines lw 2 title 'RRTConnect*+S, closest', 'vine_families.dat' index 1 using ($1*2**(-0.037500000000000006)):6:7:8 with yerrorlines lw 2 title 'RRTConnect*+S, random', 'vine_families.dat' index 2 using ($1*2**(-0.0125)):6:7:8 with yerrorlines lw 2 title 'hybrid-discrete-nlopt-auglag, closest', 'vine_families.dat' index 3 using ($1*2**(0.0125)):6:7:8 with yerrorlines lw 2 title 'hybrid-discrete-nlopt-auglag, random', 'vine_families.dat' index 4 using ($1*2**(0.037500000000000006)):6:7:8 with yerrorlines lw 2 title 'optimiser-discrete, closest', 'vine_families.dat' index 5 using ($1*2**(0.0625)):6:7:8 with yerrorlines lw 2 title 'optimiser-discrete, random'
unset multiplot

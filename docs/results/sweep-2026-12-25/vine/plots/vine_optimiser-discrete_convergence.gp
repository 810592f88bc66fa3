if (!exists("fmt")) fmt = 'png'
if (!exists("tmp")) tmp = '.tmp'
if (fmt eq 'png') { set terminal pngcairo size 1000,800 font ',11' } else { set terminal svg size 1000,800 font 'sans,11' }
set output 'vine_optimiser-discrete_convergence.'.fmt.tmp
set grid
set key below horizontal noenhanced
set style data yerrorlines
set autoscale fix
set offsets graph 0.03, graph 0.03, graph 0.06, graph 0.06
set key maxcols 4
set title 'vine: optimiser-discrete, mean path length over the runs solved by then, 95% intervals' noenhanced
set logscale x 10
set xlabel 'planning budget (s)'
set ylabel 'path length (rad)'
plot 'vine_optimiser-discrete_convergence.dat' index 0 using ($1*10**(-0.08750000000000001)):2:3 with yerrorlines lw 2 title 'closest, N = 1', 'vine_optimiser-discrete_convergence.dat' index 1 using ($1*10**(-0.0625)):2:3 with yerrorlines lw 2 title 'closest, N = 5', 'vine_optimiser-discrete_convergence.dat' index 2 using ($1*10**(-0.037500000000000006)):2:3 with yerrorlines lw 2 title 'closest, N = 32', 'vine_optimiser-discrete_convergence.dat' index 3 using ($1*10**(-0.0125)):2:3 with yerrorlines lw 2 title 'closest, N = all', 'vine_optimiser-discrete_convergence.dat' index 4 using ($1*10**(0.0125)):2:3 with yerrorlines lw 2 title 'random, N = 1', 'vine_optimiser-discrete_convergence.dat' index 5 using ($1*10**(0.037500000000000006)):2:3 with yerrorlines lw 2 title 'random, N = 5', 'vine_optimiser-discrete_convergence.dat' index 6 using ($1*10**(0.0625)):2:3 with yerrorlines lw 2 title 'random, N = 32', 'vine_optimiser-discrete_convergence.dat' index 7 using ($1*10**(0.08750000000000001)):2:3 with yerrorlines lw 2 title 'random, N = all'

if (!exists("fmt")) fmt = 'png'
if (!exists("tmp")) tmp = '.tmp'
if (fmt eq 'png') { set terminal pngcairo size 1400,1000 font ',11' } else { set terminal svg size 1400,1000 font 'sans,11' }
set output 'vine_optimiser-discrete_improvement.'.fmt.tmp
set grid
set key below horizontal noenhanced
set style data yerrorlines
set autoscale fix
set offsets graph 0.03, graph 0.03, graph 0.06, graph 0.06
set multiplot layout 2,2 columnsfirst title 'vine: optimiser-discrete, improvement over N = 1 at each checkpoint, 95% intervals' noenhanced
set logscale x 2
set xlabel 'goal configurations N'
set title 'closest goals' noenhanced
set ylabel 'path length: shorter than N = 1 (%)'
plot 'vine_optimiser-discrete_improvement.dat' index 0 using ($1*2**(-0.05)):2:3 with yerrorlines lw 2 title '0.1 s', 'vine_optimiser-discrete_improvement.dat' index 1 using ($1*2**(-0.025)):2:3 with yerrorlines lw 2 title '0.2 s', 'vine_optimiser-discrete_improvement.dat' index 2 using ($1*2**(0)):2:3 with yerrorlines lw 2 title '0.5 s', 'vine_optimiser-discrete_improvement.dat' index 3 using ($1*2**(0.025)):2:3 with yerrorlines lw 2 title '1 s', 'vine_optimiser-discrete_improvement.dat' index 4 using ($1*2**(0.05)):2:3 with yerrorlines lw 2 title '2 s'
set title 'closest goals' noenhanced
set ylabel 'execution time: faster than N = 1 (%)'
plot 'vine_optimiser-discrete_improvement.dat' index 0 using ($1*2**(-0.05)):4:5 with yerrorlines lw 2 title '0.1 s', 'vine_optimiser-discrete_improvement.dat' index 1 using ($1*2**(-0.025)):4:5 with yerrorlines lw 2 title '0.2 s', 'vine_optimiser-discrete_improvement.dat' index 2 using ($1*2**(0)):4:5 with yerrorlines lw 2 title '0.5 s', 'vine_optimiser-discrete_improvement.dat' index 3 using ($1*2**(0.025)):4:5 with yerrorlines lw 2 title '1 s', 'vine_optimiser-discrete_improvement.dat' index 4 using ($1*2**(0.05)):4:5 with yerrorlines lw 2 title '2 s'
set title 'random goals' noenhanced
set ylabel 'path length: shorter than N = 1 (%)'
plot 'vine_optimiser-discrete_improvement.dat' index 5 using ($1*2**(-0.05)):2:3 with yerrorlines lw 2 title '0.1 s', 'vine_optimiser-discrete_improvement.dat' index 6 using ($1*2**(-0.025)):2:3 with yerrorlines lw 2 title '0.2 s', 'vine_optimiser-discrete_improvement.dat' index 7 using ($1*2**(0)):2:3 with yerrorlines lw 2 title '0.5 s', 'vine_optimiser-discrete_improvement.dat' index 8 using ($1*2**(0.025)):2:3 with yerrorlines lw 2 title '1 s', 'vine_optimiser-discrete_improvement.dat' index 9 using ($1*2**(0.05)):2:3 with yerrorlines lw 2 title '2 s'
set title 'random goals' noenhanced
set ylabel 'execution time: faster than N = 1 (%)'
plot 'vine_optimiser-discrete_improvement.dat' index 5 using ($1*2**(-0.05)):4:5 with yerrorlines lw 2 title '0.1 s', 'vine_optimiser-discrete_improvement.dat' index 6 using ($1*2**(-0.025)):4:5 with yerrorlines lw 2 title '0.2 s', 'vine_optimiser-discrete_improvement.dat' index 7 using ($1*2**(0)):4:5 with yerrorlines lw 2 title '0.5 s', 'vine_optimiser-discrete_improvement.dat' index 8 using ($1*2**(0.025)):4:5 with yerrorlines lw 2 title '1 s', 'vine_optimiser-discrete_improvement.dat' index 9 using ($1*2**(0.05)):4:5 with yerrorlines lw 2 title '2 s'
unset multiplot

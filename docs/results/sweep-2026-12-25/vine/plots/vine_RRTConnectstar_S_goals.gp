if (!exists("fmt")) fmt = 'png'
if (!exists("tmp")) tmp = '.tmp'
if (fmt eq 'png') { set terminal pngcairo size 1400,1400 font ',11' } else { set terminal svg size 1400,1400 font 'sans,11' }
set output 'vine_RRTConnectstar_S_goals.'.fmt.tmp
set grid
set key below horizontal noenhanced
set style data yerrorlines
set autoscale fix
set offsets graph 0.03, graph 0.03, graph 0.06, graph 0.06
set multiplot layout 3,2 title 'vine: RRTConnect*+S, 2 s budget, means with 95% intervals' noenhanced
set logscale x 2
set xlabel 'goal configurations N'
set ylabel 'path length (rad)'
plot 'vine_RRTConnectstar_S_goals.dat' index 0 using ($1*2**(-0.0125)):2:3 with yerrorlines lw 2 title 'closest', 'vine_RRTConnectstar_S_goals.dat' index 1 using ($1*2**(0.0125)):2:3 with yerrorlines lw 2 title 'random'
set ylabel 'path length: shorter than N = 1 (%)'
plot 'vine_RRTConnectstar_S_goals.dat' index 0 using ($1*2**(-0.0125)):6:7 with yerrorlines lw 2 title 'closest', 'vine_RRTConnectstar_S_goals.dat' index 1 using ($1*2**(0.0125)):6:7 with yerrorlines lw 2 title 'random'
set ylabel 'execution time (s)'
plot 'vine_RRTConnectstar_S_goals.dat' index 0 using ($1*2**(-0.0125)):4:5 with yerrorlines lw 2 title 'closest', 'vine_RRTConnectstar_S_goals.dat' index 1 using ($1*2**(0.0125)):4:5 with yerrorlines lw 2 title 'random'
set ylabel 'execution time: faster than N = 1 (%)'
plot 'vine_RRTConnectstar_S_goals.dat' index 0 using ($1*2**(-0.0125)):8:9 with yerrorlines lw 2 title 'closest', 'vine_RRTConnectstar_S_goals.dat' index 1 using ($1*2**(0.0125)):8:9 with yerrorlines lw 2 title 'random'
set ylabel 'runs solved (%, Wilson interval)'
plot 'vine_RRTConnectstar_S_goals.dat' index 0 using ($1*2**(-0.0125)):12:13:14 with yerrorlines lw 2 title 'closest', 'vine_RRTConnectstar_S_goals.dat' index 1 using ($1*2**(0.0125)):12:13:14 with yerrorlines lw 2 title 'random'
set ylabel 'time to the first path (s)'
plot 'vine_RRTConnectstar_S_goals.dat' index 0 using ($1*2**(-0.0125)):15:16 with yerrorlines lw 2 title 'closest', 'vine_RRTConnectstar_S_goals.dat' index 1 using ($1*2**(0.0125)):15:16 with yerrorlines lw 2 title 'random'
unset multiplot

$ tsim run configs/experiments/fast9_puma560.json --set implementation=specialised | head -n 15
fast9_puma560: 6 joints, 20 samples, dt 0.001 s, float precision, hold predictor, specialised implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1612.10    1301.25  1.239    3829.39    3186.66     3/2    6334.16     1.00   1.00  fast9x1
prediction           12     843.00     359.49  2.345    1245.19    2681.86     5/1    5343.68     1.91   0.16  fast9x2
modified              6     799.49     326.60  2.448    1321.63    2624.80     5/2    4904.18     2.02   0.34  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1517.75    1301.25  1.166    4810.80    2992.60     1/2    2992.60     1.00   1.00  fast9x1
prediction           12     381.38     364.28  1.047    1454.26    2333.27     7/1    3968.39     3.98   0.33  fast9x2
modified              6     406.89     326.60  1.246    1550.14    2079.27     9/3    5091.22     3.73   0.62  fast9x1

host I/O (host-fed period - free-running period): sequential 94.35 prediction 461.62 modified 392.60

$ tsim run configs/experiments/fast9_puma560.json --set algorithm=newton_euler | head -n 15
fast9_puma560: 6 joints, 20 samples, dt 0.001 s, float precision, hold predictor, general implementation, newton_euler algorithm (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1314.47    1075.50  1.222    3217.61    2631.48     3/2    5229.38     1.00   1.00  fast9x1
prediction           12     726.20     205.55  3.533     377.94    1974.74     9/1    6236.69     1.81   0.15  fast9x2
modified              6     708.30     179.25  3.951    1035.04    2084.75     5/1    3895.14     1.86   0.31  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1222.00    1075.50  1.136    3701.55    2418.75     3/2    4862.75     1.00   1.00  fast9x1
prediction           12     232.81     204.32  1.139     521.01    1510.59       -          -     5.25   0.44  fast9x2
modified              6     212.95     179.25  1.188     747.53    1521.75     8/1    2915.34     5.74   0.96  fast9x1

host I/O (host-fed period - free-running period): sequential 92.47 prediction 493.38 modified 495.36

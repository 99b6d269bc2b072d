$ tsim run configs/experiments/fast9_puma560.json --set implementation=specialised | head -n 15
fast9_puma560: 6 joints, 20 samples, dt 0.001 s, float precision, hold predictor, specialised implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1759.35    1447.75  1.215    4181.16    3385.46     1/2    3385.46     1.00   1.00  fast9x1
prediction           12     922.66     373.46  2.471    1316.74    2893.20     4/1    4822.61     1.91   0.16  fast9x2
modified              6     847.79     366.30  2.314    1296.90    2771.96     6/1    5720.27     2.08   0.35  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1664.25    1447.75  1.150    5286.05    3278.65     1/2    3278.65     1.00   1.00  fast9x1
prediction           12     399.43     382.33  1.045    1489.40    2489.04     7/1    4230.51     4.17   0.35  fast9x2
modified              6     446.41     366.30  1.219    1759.53    2227.68       -          -     3.73   0.62  fast9x1

host I/O (host-fed period - free-running period): sequential 95.10 prediction 523.23 modified 401.39

$ tsim run configs/experiments/fast9_puma560_buffering.json | head -n 15
fast9_puma560_buffering: 6 joints, 40 samples, dt 0.001 s, float precision, hold predictor (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     803.54     337.04  2.384    1183.17    2554.87     4/1    4290.52     1.77   0.15  fast9x2
prediction double    12     846.88     184.43  4.592    1319.85    2626.89     5/2    4609.45     1.68   0.14  fast9x2
modified              6     763.01     280.35  2.722    1266.08    2460.49     5/2    4693.84     1.87   0.31  fast9x1
modified double       6     773.61     280.35  2.759    1286.76    2628.74     5/2    4584.40     1.84   0.31  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     359.11     341.83  1.051    1555.33    2145.13     6/1    3293.44     3.70   0.31  fast9x2
prediction double    12     224.34     190.15  1.180    1025.84    2225.49       -          -     5.92   0.49  fast9x2
modified              6     360.55     280.35  1.286    1357.46    1887.41     9/3    4553.26     3.69   0.61  fast9x1
modified double       6     375.25     280.35  1.339    1556.30    2050.62     4/1    2907.45     3.54   0.59  fast9x1

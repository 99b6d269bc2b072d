$ tsim run configs/experiments/fast9_puma560_buffering.json --set link_speed_mbit_s=5 | head -n 15
fast9_puma560_buffering: 6 joints, 40 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12    1748.40     895.36  1.953    2953.03    7998.90     3/1   10518.58     1.57   0.13  fast9x2
prediction double    12    1748.37     662.84  2.638    2963.93    8064.72     6/1   13650.11     1.57   0.13  fast9x2
modified              6    1286.59     406.65  3.164    2479.19    5520.16     5/1    9998.48     2.14   0.36  fast9x1
modified double       6    1293.47     406.65  3.181    2495.09    5700.82     5/1    9981.22     2.13   0.35  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     922.95     900.59  1.025    2254.15    7544.95     6/4   10908.55     2.88   0.24  fast9x2
prediction double    12     760.59     738.02  1.031    2500.06    7545.40       -          -     3.49   0.29  fast9x2
modified              6     645.83     406.65  1.588    1728.95    4872.38    12/2   11610.27     4.11   0.69  fast9x1
modified double       6     530.96     406.65  1.306    1971.85    5124.50       -          -     5.00   0.83  fast9x1

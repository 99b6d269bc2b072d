$ tsim run configs/experiments/fast9_puma560.json | head -n 15
fast9_puma560: 6 joints, 20 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2486.90    2175.30  1.143    6007.86    4560.68     3/2    9702.88     1.00   1.00  fast9x1
prediction           12     834.18     390.81  2.134    1421.21    3571.36     6/1    6995.67     2.98   0.25  fast9x2
modified              6     805.71     362.55  2.222    1494.93    3440.35     9/2    9114.69     3.09   0.51  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2391.80    2175.30  1.100    7361.30    4641.45     1/2    4641.45     1.00   1.00  fast9x1
prediction           12     421.04     389.86  1.080    1456.03    3202.51     7/1    5049.86     5.68   0.47  fast9x2
modified              6     442.66     362.55  1.221    1511.92    2929.93       -          -     5.40   0.90  fast9x1

host I/O (host-fed period - free-running period): sequential 95.10 prediction 413.14 modified 363.06

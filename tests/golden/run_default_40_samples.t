$ tsim run configs/experiments/fast9_puma560.json --samples 40 | sed -n 3,15p
host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2481.28    2175.30  1.141    5912.52    4522.43     2/2    5334.43     1.00   1.00  fast9x1
prediction           12     834.18     390.81  2.134    1421.21    3571.36     6/1    6995.67     2.97   0.25  fast9x2
modified              6     803.09     362.55  2.215    1501.51    3438.85     6/8    6819.85     3.09   0.51  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2387.30    2175.30  1.097    7090.98    4613.85     3/2    9388.45     1.00   1.00  fast9x1
prediction           12     420.21     389.86  1.078    1620.28    3202.51    15/1    8408.07     5.68   0.47  fast9x2
modified              6     466.54     362.55  1.287    1417.72    2928.43       -          -     5.12   0.85  fast9x1

host I/O (host-fed period - free-running period): sequential 93.97 prediction 413.97 modified 336.55

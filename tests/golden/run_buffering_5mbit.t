$ tsim run configs/experiments/fast9_puma560_buffering.json --set link_speed_mbit_s=5 | head -n 15
fast9_puma560_buffering: 6 joints, 40 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12    1353.44     833.72  1.623    2258.68    5882.51     5/1   10840.76     1.83   0.15  fast9x2
prediction double    12    1362.37     623.63  2.185    2267.03    5937.77     4/2    7320.72     1.82   0.15  fast9x2
modified              6    1456.58     362.55  4.018    2573.31    5145.31     5/2    9351.17     1.70   0.28  fast9x1
modified double       6    1448.48     362.55  3.995    2573.04    5173.68     4/7    8014.69     1.71   0.29  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     862.08     847.38  1.017    3217.26    5463.72    12/1   13103.65     2.77   0.23  fast9x2
prediction double    12     713.98     643.57  1.109    3771.97    5723.35    17/2   14749.30     3.34   0.28  fast9x2
modified              6     616.16     362.55  1.700    1644.88    4610.80    11/1   10399.06     3.87   0.65  fast9x1
modified double       6     518.23     362.55  1.429    1889.34    4832.30       -          -     4.61   0.77  fast9x1

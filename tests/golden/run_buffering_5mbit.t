$ tsim run configs/experiments/fast9_puma560_buffering.json --set link_speed_mbit_s=5 | head -n 15
fast9_puma560_buffering: 6 joints, 40 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12    1353.44     833.72  1.623    2258.68    5882.51     5/1   10840.76     1.84   0.15  fast9x2
prediction double    12    1362.37     623.63  2.185    2267.03    5937.77     4/2    7320.72     1.83   0.15  fast9x2
modified              6    1457.49     362.55  4.020    2573.74    5146.89     4/2    8239.81     1.71   0.29  fast9x1
modified double       6    1470.62     362.55  4.056    2593.66    5175.76     5/2    9309.88     1.69   0.28  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     863.90     847.53  1.019    3307.18    5465.97     6/1    7938.84     2.77   0.23  fast9x2
prediction double    12     713.98     643.57  1.109    3880.73    5569.58    10/2    9819.00     3.35   0.28  fast9x2
modified              6     617.05     362.55  1.702    1637.46    4611.55    10/2    9814.14     3.88   0.65  fast9x1
modified double       6     511.46     362.55  1.411    1868.68    4835.55       -          -     4.68   0.78  fast9x1
